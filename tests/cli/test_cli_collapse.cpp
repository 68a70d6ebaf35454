// granvisc collapse from the outside: bad flags refused before any work, an existing --out
// folder kept, the --json summary's contract, the text summary of a ring, empty contour levels,
// examples/collapse_accuracy.py against this binary, and the aspect sweep's folder and script.
// (Signals: collapse_signals.sh.)
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "run_cli.hpp"

using granvisc::test::line_count;
using granvisc::test::run_cli;
using nlohmann::json;

namespace {
std::filesystem::path fresh_dir(const std::string& name) { return granvisc::test::fresh_dir("collapse", name); }
}  // namespace

TEST_CASE("collapse: each bad flag exits 2 before any work, one line on stderr naming the value, nothing on stdout",
          "[cli][collapse]") {
    // the flags | what the one line must contain
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"--run --cell 0.0031", "numerics.cell = 0.0031"},
        {"--run --case cylinder-medium", "geometry.case: unknown case 'cylinder-medium' (known: "},
        {"--run --models dp,xx", "effects.yield_surface[1]: unknown yield surface 'xx'"},
        {"--run --phi 95", "material.phi_deg: 95 deg is out of range"},
        {"--run --nu-max 1e-6", "nu_max = 1e-06"},
        {"--run --diagnostics profiles,nonsense", "effects.diagnostics[1]: unknown diagnostics 'nonsense'"},
        {"--run --h0 0.25", "geometry.h0 = 0.25: expected < geometry.domain_z = 0.2 m"},
        {"--run --t-end -1", "numerics.t_end: -1 s is out of range"},
        {"--run --linear-solver gmres", "numerics.linear_solver: unknown linear solver 'gmres'"},
        {"--run --advection central", "numerics.advection: unknown advection 'central'"},
        {"--run --momentum-transport lagrangian",
         "numerics.momentum_transport: unknown momentum transport 'lagrangian'"},
        {"--run --wall-viscosity slip", "numerics.wall_viscosity: unknown wall viscosity 'slip'"},
        {"--run --time-scheme crank", "numerics.time_scheme: unknown time scheme 'crank' (known: bdf2, euler)"},
        {"--run --viscosity-corrections 6", "numerics.viscosity_corrections: 6 is out of range: expected [0, 5]"},
        {"--run --max-courant 0", "numerics.max_courant: 0 is out of range"},
        {"--run --contour-levels 0.1,1.5", "output.contour_levels[1]: 1.5 is out of range"},
        {"--sweep-aspect 0", "geometry.sweep_aspect[0]: 0 is out of range: expected > 0"},
        {"--sweep-aspect 0.5,-1", "geometry.sweep_aspect[1]: -1 is out of range"},
        {"--sweep-aspect=", "--sweep-aspect"},
        {"--sweep-aspect abc", "is not a number"},
        {"--sweep-aspect 2,1", "expected > the one before it, 2 (an increasing list)"},
        {"--sweep-aspect 1 --cell 0.01", "--cell 0.01: not used by --sweep-aspect"},
        {"--sweep-aspect 1 --case ring", "laws are for cylinders (expected --shape cylinder)"},
        {"--sweep-aspect 1 --models auto", "--models auto: the sweep runs every model"},
        {"--sweep-aspect 1 --sweep-hold mass", "geometry.sweep_held_fixed: unknown sweep held fixed 'mass'"},
    };
    for (const auto& [flags, expect] : cases) {
        INFO("collapse " << flags);
        const auto r = run_cli("collapse " + flags);
        CHECK(r.code == 2);
        CHECK(r.out.empty());
        CHECK(line_count(r.err) == 1);
        CHECK_THAT(r.err, Catch::Contains(expect));
    }
}

TEST_CASE("collapse: an existing --out folder is refused without --force and left untouched", "[cli][collapse]") {
    const auto dir = fresh_dir("existing");
    const auto out = dir / "existing";
    std::filesystem::create_directories(out);
    { std::ofstream(out / "x") << "kept"; }
    const auto r = run_cli("collapse --run --cell 0.02 --case cylinder-tall --out '" + out.string() + "'");
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK(line_count(r.err) == 1);
    CHECK_THAT(r.err, Catch::Contains("--force"));
    CHECK(granvisc::test::slurp(out / "x") == "kept");
    CHECK(std::distance(std::filesystem::directory_iterator(out), std::filesystem::directory_iterator()) == 1);
    CHECK(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()) == 1);
    std::filesystem::remove_all(dir);
}

TEST_CASE("collapse --json: one document with the fixed keys, the second model's deposit compared with the first's",
          "[cli][collapse]") {
    const auto r =
        run_cli("collapse --run --case cylinder-tall --cell 0.02 --t-end 0.2 --models dp,mn --threads 1 --json");
    REQUIRE(r.code == 0);
    const json d = json::parse(r.out);  // throws unless stdout is exactly one JSON document
    CHECK(d["case"] == "cylinder-tall");
    CHECK(d.contains("scene"));
    const json& runs = d["runs"];
    REQUIRE(runs.size() == 2);
    for (const char* k : {"model", "runout", "final_height", "volume_error", "steps", "dt_mean", "wall_s",
                          "dissipation_fraction_lode_5deg"})
        CHECK(runs[0].contains(k));
    CHECK_FALSE(runs[0].contains("deposit_difference"));
    const json& dd = runs[1]["deposit_difference"];
    CHECK(dd["reference"] == "dp");
    // the runout change is the runouts' ratio - 1
    CHECK(std::fabs(dd["runout"].get<double>() -
                    (runs[1]["runout"].get<double>() / runs[0]["runout"].get<double>() - 1)) < 1e-12);
    CHECK(dd["contours"].size() == 3);
    CHECK(dd["volume"].get<double>() >= 0);
    CHECK(dd["volume"].get<double>() < 1);
    // the contours at 5%, 10%, 20% of h0 = 0.2 m, ordered outward-in below the runout
    const json& c = runs[0]["contours"];
    REQUIRE(c.size() == 3);
    const double f[3] = {0.05, 0.1, 0.2};
    for (int k = 0; k < 3; ++k) CHECK(std::fabs(c[k]["h"].get<double>() - f[k] * 0.2) < 1e-15);
    CHECK(runs[0]["runout"].get<double>() >= c[0]["r"].get<double>());
    CHECK(c[0]["r"].get<double>() >= c[1]["r"].get<double>());
    CHECK(c[1]["r"].get<double>() >= c[2]["r"].get<double>());
    CHECK(c[2]["r"].get<double>() > 0);
}

TEST_CASE(
    "collapse: a scene without contour levels: no contours, the deposits still compared (the flag refuses "
    "an empty list)",
    "[cli][collapse]") {
    const auto scene = std::filesystem::temp_directory_path() / ("granvisc-levels-" + std::to_string(::getpid()));
    std::ofstream(scene) << R"({"command": "collapse", "output": {"contour_levels": []}})";
    const auto r =
        run_cli("collapse --run --cell 0.02 --t-end 0.02 --models dp,mn --threads 1 --diagnostics none --scene '" +
                scene.string() + "' --json");
    std::filesystem::remove(scene);
    REQUIRE(r.code == 0);
    CHECK(run_cli("collapse --contour-levels ''").code == 2);
    const json runs = json::parse(r.out)["runs"];
    REQUIRE(runs.size() == 2);
    CHECK(runs[0]["contours"].empty());
    const json& dd = runs[1]["deposit_difference"];
    CHECK(dd["contours"].empty());
    CHECK(dd["volume"].get<double>() >= 0);
    CHECK(dd.contains("runout"));
}

TEST_CASE("collapse: the text summary of a ring (no Lube et al. runout) prints no nan", "[cli][collapse]") {
    const auto r = run_cli(
        "collapse --run --case ring --cell 0.02 --t-end 0.02 --models dp,mn --threads 1 "
        "--diagnostics none");
    REQUIRE(r.code == 0);
    CHECK_THAT(r.out, Catch::Contains("mn against dp"));
    std::string lower = r.out;
    for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    CHECK(lower.find("nan") == std::string::npos);
}

TEST_CASE("examples/collapse_accuracy.py --quick writes its seven tables from this binary, without nan",
          "[cli][collapse]") {
    const auto dir = fresh_dir("accuracy");
    const auto md = dir / "accuracy.md";
    const std::string cmd = "python3 '" + std::string(GRANVISC_SOURCE_DIR) +
                            "/examples/collapse_accuracy.py' --quick --threads 1 --exe '" + GRANVISC_EXE + "' > '" +
                            md.string() + "'";
    REQUIRE(std::system(cmd.c_str()) == 0);
    const std::string text = granvisc::test::slurp(md);
    int headers = 0, rows = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        const std::string line = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
        headers += line.rfind("#### ", 0) == 0;
        rows += line.rfind("| ", 0) == 0;
        if (end == std::string::npos) break;
        start = end + 1;
    }
    CHECK(headers == 7);
    CHECK(rows == 27);
    CHECK(text.find("nan") == std::string::npos);
    CHECK(text.find("NaN") == std::string::npos);
    std::filesystem::remove_all(dir);
}

namespace {
/// The lines of a text that start with a prefix.
int count_prefixed(const std::string& text, const std::string& prefix) {
    int n = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        n += text.compare(start, prefix.size(), prefix) == 0;
        if (end == std::string::npos) break;
        start = end + 1;
    }
    return n;
}
}  // namespace

TEST_CASE(
    "collapse --sweep-aspect writes sweep.json, sweep.txt and a two-panel sweep.svg, and refuses an existing folder",
    "[cli][collapse]") {
    const auto dir = fresh_dir("sweep");
    const auto out = dir / "sweep_out";
    const auto r = run_cli("collapse --sweep-aspect 0.5,2 --sweep-cells 4 --models dp,mn --sweep-workers 2 --out '" +
                           out.string() + "'");
    REQUIRE(r.code == 0);
    CHECK(r.out.find("output: ") != std::string::npos);
    const std::string svg = granvisc::test::slurp(out / "sweep.svg");
    int svgs = 0;
    for (std::size_t p = svg.find("<svg"); p != std::string::npos; p = svg.find("<svg", p + 1)) ++svgs;
    CHECK(svgs == 3);  // the figure and its two panels
    CHECK(svg.find("Lube: runout") != std::string::npos);
    CHECK(svg.find("MC and MN against DP") != std::string::npos);
    CHECK(count_prefixed(granvisc::test::slurp(out / "sweep.txt"), "2 ") >= 1);
    const json d = json::parse(granvisc::test::slurp(out / "sweep.json"));
    CHECK(d["document"] == "collapse-sweep");
    REQUIRE(d["points"].size() == 2);
    CHECK(d["points"][0]["a"] == 0.5);
    CHECK(d["points"][1]["a"] == 2.0);
    CHECK(d["models"] == json::array({"dp", "mn"}));
    const auto again = run_cli("collapse --sweep-aspect 0.5 --sweep-cells 4 --out '" + out.string() + "'");
    CHECK(again.code == 2);
    CHECK_THAT(again.err, Catch::Contains("--force"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("examples/collapse_sweep_accuracy.py --quick writes its two tables from this binary, without nan",
          "[cli][collapse]") {
    const auto dir = fresh_dir("sweep-accuracy");
    const auto md = dir / "sweep_accuracy.md";
    const std::string cmd = "python3 '" + std::string(GRANVISC_SOURCE_DIR) +
                            "/examples/collapse_sweep_accuracy.py' --quick --exe '" + GRANVISC_EXE + "' > '" +
                            md.string() + "'";
    REQUIRE(std::system(cmd.c_str()) == 0);
    const std::string text = granvisc::test::slurp(md);
    CHECK(count_prefixed(text, "#### ") == 2);
    CHECK(count_prefixed(text, "| ") == 7);
    CHECK(text.find("nan") == std::string::npos);
    CHECK(text.find("NaN") == std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST_CASE("examples/collapse_mu_i.py --quick writes its three tables from this binary, without nan",
          "[cli][collapse]") {
    const auto dir = fresh_dir("mu-i");
    const auto md = dir / "mu_i.md";
    const std::string cmd = "python3 '" + std::string(GRANVISC_SOURCE_DIR) +
                            "/examples/collapse_mu_i.py' --quick --granvisc '" + GRANVISC_EXE + "' > '" + md.string() +
                            "' 2> /dev/null";
    REQUIRE(std::system(cmd.c_str()) == 0);
    const std::string text = granvisc::test::slurp(md);
    CHECK(count_prefixed(text, "#### ") == 3);  // the body, against constant friction, the ill-posed shares
    CHECK(count_prefixed(text, "| ") == 11);    // each table its header and rows: 3, 3, 2
    CHECK(text.find("nan") == std::string::npos);
    CHECK(text.find("NaN") == std::string::npos);
    std::filesystem::remove_all(dir);
}
