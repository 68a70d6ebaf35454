// tests/solver1d: `granvisc shallow` run as a user would (the built binary, GRANVISC_EXE).
// Checks: --json is exactly one JSON document with the keys issue 3 fixes; text by default;
// --mode 1d reports the Bagnold error; --svg writes a file and refuses to overwrite it without
// --force; bad input exits 2 with one line on stderr and nothing on stdout; an IDA failure
// exits 1 naming the flag and the station.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <vector>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>

#include "granvisc/scene/scene.hpp"
#include "../cli/run_cli.hpp"
#include "granvisc/rheology/material.hpp"
#include "granvisc/solver1d/layer.hpp"

using granvisc::test::line_count;
using granvisc::test::run_cli;
using nlohmann::json;

TEST_CASE("shallow CLI: --json is one document with the fixed keys", "[solver1d][cli]") {
    const auto r = run_cli("shallow --eps 0.01,0.02 --models dp,mc,mn --nz 32 --stations 20 --json");
    REQUIRE(r.code == 0);
    const json d = json::parse(r.out);  // throws if stdout is not exactly one JSON document
    REQUIRE(d["runs"].size() == 6);
    for (const auto& run : d["runs"]) {
        for (const char* k : {"eps", "model", "lode_max_deg", "lode_eq45_deg", "flux_rel_diff_vs_dp",
                              "dissipation_fraction_lode_5deg", "steps", "wall_s"})
            CHECK(run.contains(k));
        CHECK(run["lode_max_deg"].get<double>() > 0.0);
        CHECK(run["stats"].contains("jacobian_evals"));
    }
    CHECK(d["runs"][0]["model"] == "dp");
    CHECK(d["runs"][0]["flux_rel_diff_vs_dp"].get<double>() == 0.0);
    CHECK(d.contains("lode_exponent"));
    CHECK(d.contains("eps_threshold"));
    CHECK(d["options"]["rtol"].get<double>() == 1e-6);  // the tolerances are echoed
    CHECK(d["options"]["nz"].get<int>() == 32);
}

TEST_CASE("shallow CLI: text by default, and the 1D mode against Bagnold", "[solver1d][cli]") {
    const auto t = run_cli("shallow --eps 0.01 --models dp --nz 16 --stations 10");
    REQUIRE(t.code == 0);
    CHECK(t.out.find("max|theta|") != std::string::npos);
    CHECK(t.err.empty());
    const auto r = run_cli("shallow --mode 1d --nz 32 --models dp,mn --json");
    REQUIRE(r.code == 0);
    const json d = json::parse(r.out);
    REQUIRE(d["runs"].size() == 2);
    for (const auto& run : d["runs"]) {
        CHECK(run["error_max_rel"].get<double>() < 1e-3);
        CHECK(run["lode_max_deg"].get<double>() == 0.0);
        CHECK(run["steady"].get<bool>());
    }
}

TEST_CASE("shallow CLI: --svg is written, and not overwritten without --force", "[solver1d][cli]") {
    const auto svg =
        std::filesystem::temp_directory_path() / ("granvisc-shallow-" + std::to_string(::getpid()) + ".svg");
    std::filesystem::remove(svg);
    const std::string args =
        "shallow --eps 0.005,0.01 --models dp,mc --nz 16 --stations 10 --svg '" + svg.string() + "'";
    auto r = run_cli(args);
    REQUIRE(r.code == 0);
    REQUIRE(std::filesystem::exists(svg));
    CHECK(granvisc::test::slurp(svg).find("<svg") != std::string::npos);
    r = run_cli(args);
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    r = run_cli(args + " --force");
    CHECK(r.code == 0);
    std::filesystem::remove(svg);
}

TEST_CASE("shallow CLI: bad input exits 2 with one line and nothing on stdout", "[solver1d][cli]") {
    struct Case {
        const char* args;
        const char* expect;
    };
    const Case cases[] = {
        {"shallow --eps 0.01,abc", "--eps 'abc' is not a number"},
        {"shallow --eps 0", "geometry.eps[0]: 0 is out of range"},
        {"shallow --models dp,xx", "effects.yield_surface[1]: unknown yield surface 'xx' (known: dp, mc, mn, auto)"},
        {"shallow --nz 2", "nz = 2: expected"},
        {"shallow --rtol -1", "numerics.rtol: -1 is out of range"},
        {"shallow --slope-deg 95", "geometry.slope_deg: 95 deg is out of range"},
        {"shallow --slope-deg 15", "mu_s < tan(slope) < mu_2"},
        {"shallow --width-shape cubic",
         "geometry.width_shape: unknown width shape 'cubic' (known: exponential, linear)"},
        {"shallow --mode 3d", "geometry.mode: unknown mode '3d' (known: 1d, quasi2d)"},
        {"shallow --mode 1d --depth -1", "geometry.depth: -1 m is out of range"},
        {"shallow --gravity 0", "geometry.gravity: 0 m/s^2 is out of range: expected (0, 10000]"},
        {"shallow --slope-deg 90", "geometry.slope_deg: 90 deg is out of range: expected (0, 90)"},
        {"shallow --mu-2 0.1", "--mu-2 0.1: expected above mu_s = 0.382 ("},
        {"shallow --mu-s 0.7", "--mu-s 0.7: expected below mu_2 = 0.643 ("},
        {"shallow --slope-deg 22", "expected > 1 (a supercritical inlet)"},
    };
    for (const auto& c : cases) {
        INFO(c.args);
        const auto r = run_cli(c.args);
        CHECK(r.code == 2);
        CHECK(r.out.empty());
        CHECK(line_count(r.err) == 1);
        CHECK(r.err.find(c.expect) != std::string::npos);
    }
}

TEST_CASE("shallow CLI: an IDA failure exits 1 naming the flag and the time or station", "[solver1d][cli]") {
    auto r = run_cli("shallow --eps 0.01 --models dp --max-steps 3 --json");  // transient: the time reached
    CHECK(r.code == 1);
    CHECK(r.out.empty());
    CHECK(r.err.find("IDA_TOO_MUCH_WORK") != std::string::npos);
    CHECK(r.err.find("t [s] = ") != std::string::npos);
    r = run_cli("shallow --eps 0.01 --models dp --formulation march --max-steps 3 --json");  // the march: the station
    CHECK(r.code == 1);
    CHECK(r.err.find("IDA_TOO_MUCH_WORK") != std::string::npos);
    CHECK(r.err.find("x [m] = ") != std::string::npos);
    r = run_cli("shallow --mode 1d --max-steps 3");
    CHECK(r.code == 1);
    CHECK(r.err.find("IDA_TOO_MUCH_WORK") != std::string::npos);
    CHECK(r.err.find("t [s] = ") != std::string::npos);
}

TEST_CASE("shallow scene: auto gives DP at eps = 0.01 and Matsuoka-Nakai where the flow is not shallow",
          "[solver1d][cli][scene]") {
    const auto r = run_cli("shallow --eps 0.01,0.3 --models auto --json");
    REQUIRE(r.code == 0);
    const auto doc = nlohmann::json::parse(r.out);
    REQUIRE(doc["auto"].size() == 2);
    CHECK(doc["auto"][0]["eps"].get<double>() == 0.01);
    CHECK(doc["auto"][0]["chosen"] == "dp");
    CHECK(doc["auto"][0]["stress_error_mc_vs_dp"].get<double>() < 0.01);
    CHECK(doc["auto"][1]["chosen"] == "mn");
    CHECK(doc["scene"]["effects"]["yield_surface"][0] == "auto");
    CHECK(doc["scene"]["geometry"]["eps"].size() == 2);
}

TEST_CASE("shallow: the layer's declared parameters are its scene keys, refused in the scene's words",
          "[solver1d][cli][scene]") {
    namespace s1 = granvisc::solver1d;
    namespace sc = granvisc::scene;
    const auto keys = run_cli("shallow --scene-keys");
    REQUIRE(keys.code == 0);
    s1::LayerParams layer;
    for (const auto& p : s1::layer_parameters(layer)) {
        const std::string path = sc::key_path(p), flag = sc::flag(p);
        INFO(path);
        CHECK_THAT(keys.out, Catch::Contains("| `" + path + "` | number | " + p.unit + " | "));
        CHECK_THAT(keys.out,
                   Catch::Contains(" | " + granvisc::rheology::range_text(p) + " | `" + flag + "` | " + p.help + " |"));
        // refused in the scene's words
        const double bad = std::isfinite(p.hi) ? p.hi * 1.5 + 1 : -1.0;
        std::ostringstream shown;
        shown.precision(12);
        shown << bad;
        const auto r = run_cli("shallow " + flag + "=" + shown.str());
        CHECK(r.code == 2);
        CHECK(r.out.empty());
        CHECK_THAT(r.err, Catch::Contains(path + ": " + shown.str() + " " + p.unit + " is out of range: expected " +
                                          granvisc::rheology::range_text(p)));
    }
}

namespace {

/// The numbers of a CSV file by column name (its '#' line skipped).
std::map<std::string, std::vector<double>> read_csv(const std::filesystem::path& p) {
    std::istringstream in(granvisc::test::slurp(p));
    std::string line;
    std::vector<std::string> names;
    std::map<std::string, std::vector<double>> cols;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream cells(line);
        std::string cell;
        std::size_t k = 0;
        if (names.empty()) {
            while (std::getline(cells, cell, ',')) names.push_back(cell);
            continue;
        }
        while (std::getline(cells, cell, ',')) cols[names.at(k++)].push_back(std::stod(cell));
    }
    return cols;
}

}  // namespace

TEST_CASE("shallow CLI: --out writes the 1D profiles, whose CSV and JSON are the --json numbers", "[solver1d][cli]") {
    const auto dir = granvisc::test::fresh_dir("shallow", "out1d") / "layer";
    const auto r = run_cli("shallow --mode 1d --nz 32 --models dp,mn --json --out '" + dir.string() + "'");
    REQUIRE(r.code == 0);
    const json d = json::parse(r.out);
    REQUIRE(d["output"]["folder"] == dir.string());
    for (const auto& f : d["output"]["files"]) CHECK(std::filesystem::exists(dir / f.get<std::string>()));
    CHECK(json::parse(granvisc::test::slurp(dir / "summary.json")) == d);
    const json prof = json::parse(granvisc::test::slurp(dir / "profiles.json"));
    CHECK(prof["units"]["runs[].stations[].u[]"] == "m/s");
    CHECK(prof["scene"] == d["scene"]);
    for (std::size_t k = 0; k < 2; ++k) {
        const json& run = d["runs"][k];
        const std::string model = run["model"];
        INFO(model);
        auto cols = read_csv(dir / ("profiles_" + model + ".csv"));
        REQUIRE(cols["u_m_per_s"].size() == 33);
        CHECK(cols["u_m_per_s"].back() == Approx(run["surface_velocity"].get<double>()).epsilon(1e-14));
        CHECK(cols["tau_xz_Pa"].front() == Approx(run["basal_shear_stress"].get<double>()).epsilon(1e-14));
        // below the surface, the faces' u against Bagnold's to twice the run's own (cell-centre) error
        double e = 0;
        for (std::size_t f = 0; f < 32; ++f)
            e = std::fmax(e, std::fabs(cols["u_m_per_s"][f] - cols["u_exact_m_per_s"][f]));
        CHECK(e / run["surface_velocity_exact"].get<double>() <= 2 * run["error_max_rel"].get<double>());
        CHECK(cols["u_exact_m_per_s"].back() == Approx(run["surface_velocity_exact"].get<double>()).epsilon(1e-14));
        const json& js = prof["runs"][k]["stations"][0];
        for (const char* key : {"u", "tau_xz", "p", "normD"})
            for (std::size_t f = 0; f < 33; ++f) {
                const std::string c = key == std::string("normD") ? "normD_per_s"
                                      : key == std::string("u")   ? "u_m_per_s"
                                      : key == std::string("p")   ? "p_Pa"
                                                                  : "tau_xz_Pa";
                CHECK(js[key][f].get<double>() == Approx(cols[c][f]).epsilon(1e-14));
            }
    }
    CHECK(granvisc::test::slurp(dir / "velocity.svg").find("Bagnold") != std::string::npos);
    // an existing folder: refused without --force (exit 2, one line, untouched), replaced with it
    const auto again = run_cli("shallow --mode 1d --nz 16 --models dp --out '" + dir.string() + "'");
    CHECK(again.code == 2);
    CHECK(line_count(again.err) == 1);
    CHECK_THAT(again.err, Catch::Contains(dir.string()));
    CHECK(std::filesystem::exists(dir / "profiles_mn.csv"));
    const auto forced = run_cli("shallow --mode 1d --nz 16 --models dp --force --out '" + dir.string() + "'");
    CHECK(forced.code == 0);
    CHECK_THAT(forced.out, Catch::Contains("Wrote"));
    CHECK_FALSE(std::filesystem::exists(dir / "profiles_mn.csv"));
    std::filesystem::remove_all(dir.parent_path());
}

TEST_CASE("shallow CLI: --out writes the quasi-2D profiles and maps, a failed run writes nothing", "[solver1d][cli]") {
    const auto dir = granvisc::test::fresh_dir("shallow", "out2d") / "sweep";
    const auto r = run_cli("shallow --eps 0.05 --models dp,mn --nz 8 --nx 4 --json --out '" + dir.string() + "'");
    REQUIRE(r.code == 0);
    const json d = json::parse(r.out);
    REQUIRE(d["runs"].size() == 2);
    for (const auto& run : d["runs"]) {
        const std::string model = run["model"];
        INFO(model);
        auto cols = read_csv(dir / ("profiles_" + model + "_eps0.05.csv"));
        const json& stations = run["stations"];
        REQUIRE(cols["u_m_per_s"].size() == stations.size() * 9);
        for (std::size_t i = 0; i < stations.size(); ++i) {
            CHECK(cols["depth_m"][i * 9] == Approx(stations[i]["depth"].get<double>()).epsilon(1e-14));
            CHECK(cols["u_m_per_s"][i * 9 + 8] == Approx(stations[i]["surface_velocity"].get<double>()).epsilon(1e-14));
            CHECK(cols["tau_xz_Pa"][i * 9] == Approx(stations[i]["basal_shear_stress"].get<double>()).epsilon(1e-14));
            CHECK(std::fabs(cols["u_m_per_s"][i * 9]) <= 1e-12 * cols["u_m_per_s"][i * 9 + 8]);  // no slip
        }
        CHECK(std::filesystem::exists(dir / ("theta_" + model + "_eps0.05.svg")));
    }
    const auto text = run_cli("shallow --eps 0.05 --models dp --nz 8 --nx 4 --out '" + dir.string() + "' --force");
    CHECK(text.code == 0);
    CHECK_THAT(text.out, Catch::Contains("Wrote ") && Catch::Contains(dir.string()));
    // a failed computation (IDA's step limit) and a refusal leave no folder
    const auto failed = dir.parent_path() / "failed";
    CHECK(run_cli("shallow --eps 0.05 --models dp --max-steps 3 --out '" + failed.string() + "'").code == 1);
    CHECK(run_cli("shallow --eps 0.05 --models xx --out '" + failed.string() + "'").code == 2);
    CHECK_FALSE(std::filesystem::exists(failed));
    const auto bad = run_cli("shallow --eps 0.05 --out ''");
    CHECK(bad.code == 2);
    CHECK(line_count(bad.err) == 1);
    std::filesystem::remove_all(dir.parent_path());
}
