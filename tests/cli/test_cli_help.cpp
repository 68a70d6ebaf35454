// granvisc's --help names each value's type and choices, and `granvisc completion bash` offers
// exactly the subcommands, flags and choices that --help shows.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run_cli.hpp"

using granvisc::test::run_cli;

TEST_CASE("--help: value types and choices, not TEXT everywhere", "[cli][help]") {
    const auto e = run_cli("element --help");
    REQUIRE(e.code == 0);
    CHECK_THAT(e.out, Catch::Contains("--phi-deg FLOAT"));
    CHECK_THAT(e.out, Catch::Contains("--friction {constant,mu_i,mu_i_regularised}"));
    CHECK_THAT(e.out, Catch::Contains("--models {vm,dp,mc,mn,barodesy,auto},..."));
    CHECK_THAT(e.out, Catch::Contains("--lode-sweep INT"));
    CHECK_THAT(e.out, Catch::Contains("--tensor FLOAT,..."));
    CHECK_THAT(e.out, Catch::Contains("--batch FILE"));
    CHECK_THAT(e.out, Catch::Contains("--scene FILE"));
    const auto c = run_cli("collapse --help");
    REQUIRE(c.code == 0);
    CHECK_THAT(c.out, Catch::Contains("--out DIR"));
    CHECK_THAT(c.out, Catch::Contains("--vtk-format {xml,legacy}"));
    for (const auto* h : {&e, &c}) {  // no value left as TEXT but free text
        std::size_t n = 0;
        for (std::size_t p = h->out.find(" TEXT"); p != std::string::npos; p = h->out.find(" TEXT", p + 1)) ++n;
        CHECK(n <= 1);
    }
}

TEST_CASE("--help: the options in their groups, each line within the terminal's width", "[cli][help]") {
    const auto c = run_cli("collapse --help");
    REQUIRE(c.code == 0);
    std::size_t at = 0;
    for (const char* group :
         {"Geometry:", "Material:", "Effects:", "Numerics:", "Output:", "OpenFOAM case", "Aspect-ratio sweep"}) {
        INFO(group);
        const std::size_t here = c.out.find(std::string("\n") + group);
        REQUIRE(here != std::string::npos);
        CHECK(here > at);  // in this order
        at = here;
    }
    CHECK(c.out.find("--h0 FLOAT") < c.out.find("Material:"));
    CHECK(c.out.find("--openfoam-model") > c.out.find("OpenFOAM case"));
    CHECK(c.out.find("--rho-air") == std::string::npos);  // an old spelling: accepted, not shown
    for (const char* sub : {"", "element ", "shallow ", "collapse "}) {
        const auto h = run_cli(std::string(sub) + "--help");  // not a terminal: 100 columns
        std::istringstream lines(h.out);
        for (std::string line; std::getline(lines, line);) {
            INFO(sub << ": " << line);
            // a long name alone on its line (its help on the next) is the one exception
            if (line.find("  --") == 0 && line.find("  ", 4) == std::string::npos) continue;
            CHECK(line.size() <= 100);
        }
    }
}

TEST_CASE("renamed flags: the old spelling still sets the key, --model warns that it is --openfoam-model now",
          "[cli][help]") {
    const auto old = run_cli("element --tensor \"-1 0 1 0 0 0\" --phi 30 --print-scene");
    REQUIRE(old.code == 0);
    CHECK_THAT(old.out, Catch::Contains("\"phi_deg\": 30.0"));
    CHECK(old.err.empty());
    CHECK(run_cli("collapse --rho-air 2 --print-scene").out.find("\"air_rho\": 2.0") != std::string::npos);
    const auto model = run_cli("collapse --model mn --print-scene");
    REQUIRE(model.code == 0);
    CHECK_THAT(model.out, Catch::Contains("\"openfoam_model\": \"mn\""));
    CHECK(model.err == "granvisc: warning: --model is deprecated: use --openfoam-model\n");
    CHECK_THAT(run_cli("collapse --phi nan").err, Catch::Contains("--phi 'nan' is not a number"));
}

TEST_CASE("an empty list is refused, naming the flag with its dashes", "[cli][help]") {
    for (const char* flag : {"--write-times", "--contour-levels", "--models", "--diagnostics", "--sweep-aspect"}) {
        INFO(flag);
        const auto r = run_cli(std::string("collapse ") + flag + " ''");
        CHECK(r.code == 2);
        CHECK(r.out.empty());
        CHECK_THAT(r.err, Catch::StartsWith(std::string("granvisc: error: ") + flag + " '': expected at least one "));
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    }
    CHECK_THAT(run_cli("shallow --eps ''").err, Catch::Contains("--eps '': expected at least one number"));
    CHECK_THAT(run_cli("element --models ,").err, Catch::Contains("--models ',': expected at least one of vm, dp"));
}

TEST_CASE("completion bash: generated from the options, completes subcommands, flags and choices", "[cli][help]") {
    const auto r = run_cli("completion bash");
    REQUIRE(r.code == 0);
    const auto dir = std::filesystem::temp_directory_path() / ("granvisc-completion-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto script = dir / "granvisc.bash", probe = dir / "probe.sh";
    std::ofstream(script) << r.out;
    std::ofstream(probe)
        << "source '" << script.string() << "'\n"
        << "try() { COMP_WORDS=(\"$@\"); COMP_CWORD=$(($# - 1)); _granvisc; echo \"${COMPREPLY[*]}\"; }\n"
           "try granvisc col\n"
           "try granvisc element --friction mu\n"
           "try granvisc collapse --models dp,m\n"
           "try granvisc collapse --vtk\n";
    const std::string out_file = (dir / "out").string();
    const std::string cmd =
        "bash -n '" + script.string() + "' && bash '" + probe.string() + "' > '" + out_file + "' 2>&1";
    REQUIRE(std::system(cmd.c_str()) == 0);
    const std::string out = granvisc::test::slurp(out_file);
    CHECK(out == "collapse\nmu_i mu_i_regularised\ndp,mc dp,mn\n--vtk-format\n");
    CHECK_THAT(run_cli("completion zsh").err, Catch::Contains("zsh"));
    std::filesystem::remove_all(dir);
}
