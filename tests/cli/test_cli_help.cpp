// granvisc's --help names each value's type and choices, and `granvisc completion bash` offers
// exactly the subcommands, flags and choices that --help shows.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_cli.hpp"

using granvisc::test::run_cli;

TEST_CASE("--help: value types and choices, not TEXT everywhere", "[cli][help]") {
    const auto e = run_cli("element --help");
    REQUIRE(e.code == 0);
    CHECK_THAT(e.out, Catch::Contains("--phi FLOAT"));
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
