// tests/shallow: the depth-profile files (profiles.hpp): the CSV reads back as a table whose
// header is the declared columns and whose numbers are the stations' exactly (shortest round
// trip), and profiles.json holds the same numbers with a unit for each.
#include <catch2/catch.hpp>

#include <cmath>

#include "granvisc/io/table.hpp"
#include "granvisc/shallow/profiles.hpp"
#include "granvisc/solver1d/quasi2d.hpp"

using namespace granvisc;
using namespace granvisc::shallow;

TEST_CASE("profiles: the CSV and the JSON of a quasi-2D run hold the stations' numbers exactly", "[shallow]") {
    solver1d::LayerParams prm;
    solver1d::SpreadingParams sp;
    sp.eps = 0.05;
    solver1d::MarchOptions o;
    o.nz = 8;
    o.nx = 4;
    const solver1d::MarchResult res = solver1d::solve_quasi2d(prm, sp, o);
    const ProfileRun run{rheology::Surface::matsuoka_nakai, sp.eps, res.stations};
    CHECK(profile_csv_name(run) == "profiles_mn_eps0.05.csv");
    const std::string csv = profile_csv(run, prm);
    const std::vector<std::string> names = profile_columns(false);
    const io::Table t = io::read_table(csv, "csv", {names.size()}, {});
    REQUIRE(t.bad.empty());
    CHECK(t.header == names);
    REQUIRE(t.rows == res.stations.size() * 9);
    auto col = [&](const std::string& name) {
        return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
    };
    const io::Record rec = profiles_record({run}, prm);
    const nlohmann::json& js = rec["runs"][0]["stations"];
    for (std::size_t i = 0; i < res.stations.size(); ++i) {
        const auto& st = res.stations[i];
        for (std::size_t f = 0; f <= 8; ++f) {
            const double* row = t.values + (i * 9 + f) * t.width;
            CHECK(row[col("station")] == static_cast<double>(i));
            CHECK(row[col("x_m")] == st.x);
            CHECK(row[col("z_m")] == static_cast<double>(f) / 8.0 * st.depth);
            CHECK(row[col("u_m_per_s")] == st.u[f]);
            CHECK(row[col("theta_deg")] == Approx(st.theta[f] * 180.0 / rheology::pi).epsilon(1e-15));
            CHECK(row[col("tau_yy_Pa")] == st.tau_yy[f]);
            CHECK(row[col("p_Pa")] == st.p[f]);
            CHECK(js[i]["u"][f].get<double>() == st.u[f]);
            CHECK(js[i]["tau_xz"][f].get<double>() == st.tau_xz[f]);
        }
    }
    CHECK(rec.units().at("runs[].stations[].u[]") == "m/s");
    CHECK(rec.units().at("runs[].stations[].normD[]") == "1/s");
    CHECK(rec.units().at("runs[].stations[].theta_deg[]") == "deg");
    CHECK(rec["norm"].get<std::string>().find("sqrt(tr(A^2)/2)") != std::string::npos);
}
