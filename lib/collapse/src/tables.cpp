#include "granvisc/collapse/tables.hpp"

#include <sstream>

#include "granvisc/io/number.hpp"

namespace granvisc::collapse {

using io::significant;

std::string profiles_csv(const std::vector<RunResult>& runs) {
    std::ostringstream o;
    o << "r_m";
    for (const auto& run : runs)
        for (const auto& s : run.snapshots) o << ",h_m_" << run.model << "_" << s.label;
    o << '\n';
    if (runs.empty()) return o.str();
    for (std::size_t i = 0; i < runs.front().r.size(); ++i) {
        o << significant(runs.front().r[i], 8);
        for (const auto& run : runs)
            for (const auto& s : run.snapshots) o << ',' << significant(s.h[i], 8);
        o << '\n';
    }
    return o.str();
}

nlohmann::json profiles_json(const std::vector<RunResult>& runs) {
    nlohmann::json j;
    j["r"] = runs.empty() ? std::vector<double>{} : runs.front().r;
    j["runs"] = nlohmann::json::array();
    for (const auto& run : runs) {
        nlohmann::json r;
        r["model"] = run.model;
        r["profiles"] = nlohmann::json::array();
        for (const auto& s : run.snapshots)
            r["profiles"].push_back(
                {{"label", s.label}, {"t", s.t}, {"runout", s.runout}, {"final_height", s.final_height}, {"h", s.h}});
        j["runs"].push_back(r);
    }
    return j;
}

std::string dissipation_csv(const std::vector<RunResult>& runs) {
    std::ostringstream o;
    o << "theta_low_deg,theta_high_deg";
    for (const auto& run : runs) o << ",energy_J_" << run.model;
    o << '\n';
    if (runs.empty() || runs.front().dissipation.energy.empty()) return o.str();
    const auto& e = runs.front().dissipation.edges_deg;
    for (std::size_t b = 0; b + 1 < e.size(); ++b) {
        o << significant(e[b]) << ',' << significant(e[b + 1]);
        for (const auto& run : runs)
            o << ',' << significant(run.dissipation.energy.empty() ? 0.0 : run.dissipation.energy[b], 8);
        o << '\n';
    }
    return o.str();
}

}  // namespace granvisc::collapse
