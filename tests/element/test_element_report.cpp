// tests/element: the report of the element test (element_report.hpp):
//   - JSON: every documented key, angles in degrees, T symmetric with tr T = -3 p, DP's ratios 1,
//     null where a value is not finite (at rest), each model's own extra keys, auto when given;
//   - text: D and its invariants, one table row per model, "At rest" only at rest, auto's line;
//   - Table 1's text: three tensors of three rows, the paper's DP row (phi = 36.5 deg);
//   - the Lode-angle sweep from -30 to 30 deg, null and "-" where not finite;
//   - the effects as the scene gives them, I_1^N only for the regularised law.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "granvisc/element/element_report.hpp"
#include "granvisc/element/element_scene.hpp"

#include <map>
#include <memory>
#include <tuple>

using namespace granvisc;
using namespace granvisc::element;
namespace rh = granvisc::rheology;
using nlohmann::json;

namespace {
const rh::Sym3 txc = rh::Sym3::diagonal(-2, 1, 1);  // theta = -30 deg, ||D|| = sqrt(3)

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

bool has_line_starting(const std::vector<std::string>& ls, const std::string& start) {
    for (const auto& l : ls)
        if (l.rfind(start, 0) == 0) return true;
    return false;
}
}  // namespace

TEST_CASE("report: every key of a tensor's JSON, degrees, T symmetric with tr T = -3 p", "[element][report]") {
    Setup s;
    s.p = 1000;
    s.models = {Model(rh::Surface::drucker_prager), Model(rh::Surface::mohr_coulomb),
                Model(rh::Surface::matsuoka_nakai), Model(rh::Surface::von_mises), Model::barodesy()};
    const json j = report_json(evaluate(txc, s));
    const json& t = j["tensor"];
    for (const char* k : {"norm", "I1", "I2", "I3", "lode_angle_deg", "trace_removed", "skew_norm_removed"})
        CHECK(t.at(k).is_number());
    CHECK(t["norm"].get<double>() == Approx(std::sqrt(3.0)));
    CHECK(t["lode_angle_deg"].get<double>() == Approx(-30));
    CHECK(t["deformation"] == "triaxial compression");
    CHECK(t["D"][0][0] == -2.0);
    CHECK(j["phi_deg"].get<double>() == Approx(36.5));
    CHECK(j["p"] == 1000.0);
    CHECK(j["at_rest"] == false);
    CHECK(j["norm"].get<std::string>().find("sqrt(tr(A^2)/2)") != std::string::npos);
    CHECK(!j.contains("auto"));
    REQUIRE(j["results"].size() == 5);
    for (const auto& m : j["results"]) {
        for (const char* k :
             {"model", "eta", "eta_normD_over_p", "tdev_norm_over_p", "tdev_relative_to_dp", "t_norm_over_p",
              "t_table1_over_p", "t_table1_relative_to_dp", "T", "yield_residual", "nu", "nu_clipped", "mu"})
            CHECK(m.contains(k));
        const json& T = m["T"];
        double tr = 0;
        for (int a = 0; a < 3; ++a) {
            tr += T[a][a].get<double>();
            for (int b = 0; b < 3; ++b) CHECK(T[a][b].get<double>() == T[b][a].get<double>());
        }
        CHECK(tr == Approx(-3 * s.p));
    }
    CHECK(j["results"][0]["model"] == "dp");
    CHECK(j["results"][0]["tdev_relative_to_dp"].get<double>() == Approx(1).epsilon(1e-12));
    CHECK(j["results"][1]["tdev_relative_to_dp"].get<double>() == Approx(1.44).margin(0.01));  // Table 1
    CHECK(j["results"][2].contains("flow_rule_angle_deg"));
    CHECK(j["results"][4]["eta"].is_null());  // Barodesy: no viscosity
    CHECK(j["results"][4].contains("mn_yield_residual"));
    CHECK(j["results"][4]["non_alignment_deg"].is_number());
    CHECK(report_json(evaluate(txc, s), granvisc::io::Record().put("chosen", "mn"))["auto"]["chosen"] == "mn");
}

TEST_CASE("report: at rest, null viscosities, and the text says so", "[element][report]") {
    const Setup s;
    const Report r = evaluate(rh::Sym3{}, s);
    const json j = report_json(r);
    CHECK(j["at_rest"] == true);
    CHECK(j["results"][0]["eta"].is_null());
    CHECK(j["results"][0]["eta_normD_over_p"].is_null());
    CHECK(j["results"][0]["nu"] == s.viscosity.nu_max);
    const auto t = lines(report_text(r, s));
    CHECK(t.back() == "At rest: the stress is hydrostatic (inside every yield surface) and nu = nu_max.");
    // eta and eta|D|/p undefined ("-"), ||T_dev|| = 0, its ratio to DP's 0/0 undefined
    CHECK(has_line_starting(t, "Drucker-Prager           -        -        0       -"));
}

TEST_CASE("report: the text of a tensor: D, its invariants, one row per model, auto's line", "[element][report]") {
    Setup s;
    s.models = {Model(rh::Surface::drucker_prager), Model(rh::Surface::matsuoka_nakai)};
    const Report r = evaluate(txc, s);
    auto t = lines(report_text(r, s));
    CHECK(t[0] == "Strain rate D [1/s] used (symmetric, deviatoric):");
    CHECK(t[1] == "  [           -2            0            0 ]");
    CHECK(t[4] == "  ||D|| = 1.73205 1/s  (||A|| = sqrt(tr(A^2)/2), eq. 8)");
    CHECK(t[5] == "  I1 = 0  I2 = -3  I3 = -2");
    CHECK(t[6] == "  Lode angle = -30 deg: triaxial compression");
    CHECK(t[7] == "phi = 36.5 deg, p = 1 Pa, rho = 1430 kg/m^3, nu cap [1e-05, 1] m^2/s");
    CHECK(t[9].rfind("model            eta [Pa s]", 0) == 0);
    CHECK(t[10].rfind("Drucker-Prager  ", 0) == 0);
    CHECK(t[11].rfind("Matsuoka-Nakai  ", 0) == 0);
    CHECK(t[13] == "Stress T = 2 eta D - p I [Pa] (tension positive):");
    CHECK(!has_line_starting(t, "At rest"));
    CHECK(!has_line_starting(t, "auto:"));
    t = lines(report_text(r, s, granvisc::io::Record().put("chosen", "mn").put("reason", "why")));
    CHECK(t.back() == "auto: mn: why");
}

TEST_CASE("report: Table 1's text, three tensors of three rows, the paper's DP row", "[element][report]") {
    const Setup s;
    std::vector<Report> rows;
    for (const auto& d : table1_tensors()) rows.push_back(evaluate(d, s));
    const auto t = lines(table1_text(rows));
    CHECK(t[0] == "Table 1 of Rauter, Barker & Fellin (2020): element test, phi = 36.5 deg, p = 1 Pa");
    REQUIRE(t.size() == 5 + 9 + 3);
    // Table 1, triaxial compression, DP: eta|D|/p 0.297, |Tdev|/p 0.595, |T|/p 0.721
    CHECK(t[5].rfind("   -1.155   0.577   0.577   -30.0  dp        0.297     0.595  1.00          0.721 1.000", 0) ==
          0);
    CHECK(t[6].rfind("                                   mc ", 0) == 0);
    CHECK(t[8].find("  0.0  dp ") != std::string::npos);  // (-1, 0, 1): isochoric shear
    CHECK(t[11].find("   30.0  dp ") != std::string::npos);
}

TEST_CASE("report: the Lode-angle sweep from -30 to 30 deg, null and '-' where not finite", "[element][report]") {
    Setup s;
    s.models = {Model(rh::Surface::drucker_prager), Model::barodesy()};
    const auto sweep = lode_sweep(3, s);
    const json j = lode_sweep_json(sweep, s);
    CHECK(j["phi_deg"].get<double>() == Approx(36.5));
    REQUIRE(j["lode_sweep"].size() == 3);
    CHECK(j["lode_sweep"][0]["theta_deg"].get<double>() == Approx(-30));
    CHECK(j["lode_sweep"][2]["theta_deg"].get<double>() == Approx(30));
    CHECK(j["lode_sweep"][1]["dp"].get<double>() == Approx(std::sin(s.viscosity.friction.phi)));  // DP: mu at all theta
    CHECK(j["lode_sweep"][1]["barodesy"].is_number());
    auto t = lines(lode_sweep_text(sweep, s));
    REQUIRE(t.size() == 5);
    CHECK(t[1] == "  theta [deg]          dp    barodesy");
    CHECK(t[3].rfind("            0    0.594823", 0) == 0);
    std::vector<SweepPoint> bad = {{0.0, {NAN, 1.0}}};
    CHECK(lode_sweep_json(bad, s)["lode_sweep"][0]["dp"].is_null());
    CHECK(lines(lode_sweep_text(bad, s))[2] == "            0           -           1");
}

TEST_CASE("report: the effects as the scene names them, I_1^N only for the regularised law", "[element][report]") {
    // the element command's schema, bound to its inputs
    const auto resolved = [](const std::map<std::string, scene::FlagText>& flags) {
        auto in = std::make_unique<Inputs>();
        scene::Schema s;
        s.command = "element";
        s.add(parameters(*in));
        const scene::Resolution r = scene::resolve(s, nullptr, flags);
        return std::make_pair(request(*in, r), r.scene);
    };
    auto [rq, sc] = resolved({{"geometry.table1", "true"}, {"effects.yield_surface", "dp,auto"}});
    json e = effects_json(rq, sc);
    CHECK(e["models"] == json({"dp", "auto"}));
    CHECK(e["friction_law"] == "constant");
    CHECK(e["mn_calibration"] == "isochoric");
    CHECK(e["viscosity_cap"] == json({rq.setup.viscosity.nu_min, rq.setup.viscosity.nu_max}));
    CHECK(!e.contains("i_1n"));
    std::tie(rq, sc) = resolved({{"geometry.table1", "true"}, {"effects.friction", "mu_i_regularised"}});
    e = effects_json(rq, sc);
    CHECK(e["friction_law"] == "mu_i_regularised");
    CHECK(e["i_1n"].get<double>() == rq.setup.viscosity.friction.i_1n);
    CHECK(e["i_1n"].get<double>() > 0);
}
