// granvisc collapse: the tables of a collapse run (tables.hpp) on hand-made runs, parsed
// back: profiles.csv's header names each run's snapshots and its rows hold r and h to 8
// significant digits; profiles.json holds the same with each snapshot's numbers; dissipation.csv
// has one row per Lode-angle bin and a zero column for a run without the histogram.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "granvisc/collapse/tables.hpp"

using namespace granvisc::axisym;
using namespace granvisc::collapse;

namespace {
/// Each line of a CSV text split at its commas.
std::vector<std::vector<std::string>> cells_of(const std::string& csv) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(csv);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> row;
        std::istringstream l(line);
        for (std::string c; std::getline(l, c, ',');) row.push_back(c);
        rows.push_back(row);
    }
    return rows;
}

/// Two runs on three radii: dp with snapshots "t=0.1" and "end", mn with "end" only.
std::vector<RunResult> two_runs() {
    std::vector<RunResult> runs(2);
    RunResult &dp = runs[0], &mn = runs[1];
    dp.model = "dp";
    mn.model = "mn";
    dp.r = mn.r = {0.0025, 0.0075, 1.0 / 3};
    dp.snapshots = {{0.1, "t=0.1", {0.1, 0.05, 0.0}, 0.2, 0.1, {}, {}},
                    {0.5, "end", {0.09, 0.04, 2.0 / 3}, 0.25, 0.09, {}, {}}};
    mn.snapshots = {{0.5, "end", {0.08, 0.03, 0.0}, 0.26, 0.08, {}, {}}};
    dp.dissipation.edges_deg = {-30, 0, 30};
    dp.dissipation.energy = {1.5, 0.25};
    return runs;
}
}  // namespace

TEST_CASE("profiles.csv: r, then each run's h at each output time, 8 significant digits", "[collapse][tables]") {
    const auto rows = cells_of(profiles_csv(two_runs()));
    REQUIRE(rows.size() == 4);
    CHECK(rows[0] == std::vector<std::string>{"r_m", "h_m_dp_t=0.1", "h_m_dp_end", "h_m_mn_end"});
    CHECK(rows[1] == std::vector<std::string>{"0.0025", "0.1", "0.09", "0.08"});
    CHECK(rows[2] == std::vector<std::string>{"0.0075", "0.05", "0.04", "0.03"});
    CHECK(rows[3] == std::vector<std::string>{"0.33333333", "0", "0.66666667", "0"});
    CHECK(profiles_csv({}) == "r_m\n");
}

TEST_CASE("profiles.json: the radii and each run's snapshots with their time, runout and height",
          "[collapse][tables]") {
    const nlohmann::json j = nlohmann::json::parse(profiles_json(two_runs()).dump(1));
    CHECK(j["r"] == nlohmann::json({0.0025, 0.0075, 1.0 / 3}));
    REQUIRE(j["runs"].size() == 2);
    CHECK(j["runs"][0]["model"] == "dp");
    REQUIRE(j["runs"][0]["profiles"].size() == 2);
    const nlohmann::json& end = j["runs"][0]["profiles"][1];
    CHECK(end["label"] == "end");
    CHECK(end["t"] == 0.5);
    CHECK(end["runout"] == 0.25);
    CHECK(end["final_height"] == 0.09);
    CHECK(end["h"] == nlohmann::json({0.09, 0.04, 2.0 / 3}));
    CHECK(j["runs"][1]["profiles"][0]["h"] == nlohmann::json({0.08, 0.03, 0.0}));
    const nlohmann::json none = profiles_json({});
    CHECK(none["r"].empty());
    CHECK(none["runs"].empty());
}

TEST_CASE("dissipation.csv: one row per Lode-angle bin, a run without the histogram gives zeros",
          "[collapse][tables]") {
    const auto rows = cells_of(dissipation_csv(two_runs()));
    REQUIRE(rows.size() == 3);
    CHECK(rows[0] == std::vector<std::string>{"theta_low_deg", "theta_high_deg", "energy_J_dp", "energy_J_mn"});
    CHECK(rows[1] == std::vector<std::string>{"-30", "0", "1.5", "0"});
    CHECK(rows[2] == std::vector<std::string>{"0", "30", "0.25", "0"});
    // without the first run's histogram: the header only
    std::vector<RunResult> runs = two_runs();
    runs.front().dissipation = {};
    CHECK(dissipation_csv(runs) == "theta_low_deg,theta_high_deg,energy_J_dp,energy_J_mn\n");
}
