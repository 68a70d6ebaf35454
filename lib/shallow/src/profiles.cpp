// granvisc shallow: the depth profiles' CSV and JSON (see profiles.hpp).
#include "granvisc/shallow/profiles.hpp"

#include <cmath>
#include <functional>

#include "granvisc/io/number.hpp"
#include "granvisc/rheology/registry.hpp"

namespace granvisc::shallow {

namespace rh = granvisc::rheology;
namespace s1 = granvisc::solver1d;

namespace {

constexpr double deg = rh::pi / 180.0;

bool one_d(const ProfileRun& run) { return !std::isfinite(run.eps); }

/// One column: its CSV name, its JSON key and unit, and its value at face f of a station.
struct Column {
    const char* csv;
    const char* key;
    const char* unit;
    std::function<double(const s1::Station&, std::size_t, double sigma)> at;
};

std::vector<Column> columns(const ProfileRun& run, const s1::LayerParams& layer) {
    std::vector<Column> c = {
        {"sigma_1", "sigma", "1", [](const s1::Station&, std::size_t, double s) { return s; }},
        {"z_m", "z", "m", [](const s1::Station& st, std::size_t, double s) { return s * st.depth; }},
        {"u_m_per_s", "u", "m/s", [](const s1::Station& st, std::size_t f, double) { return st.u[f]; }},
    };
    if (one_d(run))
        c.push_back({"u_exact_m_per_s", "u_exact", "m/s", [&layer](const s1::Station& st, std::size_t, double s) {
                         return s1::bagnold_velocity(layer, st.depth, s * st.depth);
                     }});
    auto field = [](const char* csv, const char* key, const char* unit, std::vector<double> s1::Station::*v,
                    double factor = 1.0) {
        return Column{csv, key, unit,
                      [v, factor](const s1::Station& st, std::size_t f, double) { return (st.*v)[f] * factor; }};
    };
    c.push_back(field("theta_deg", "theta_deg", "deg", &s1::Station::theta, 1.0 / deg));
    c.push_back(field("normD_per_s", "normD", "1/s", &s1::Station::norm_d));
    c.push_back(field("tau_xx_Pa", "tau_xx", "Pa", &s1::Station::tau_xx));
    c.push_back(field("tau_yy_Pa", "tau_yy", "Pa", &s1::Station::tau_yy));
    c.push_back(field("tau_zz_Pa", "tau_zz", "Pa", &s1::Station::tau_zz));
    c.push_back(field("tau_xz_Pa", "tau_xz", "Pa", &s1::Station::tau_xz));
    c.push_back(field("p_Pa", "p", "Pa", &s1::Station::p));
    return c;
}

double sigma_of(std::size_t f, std::size_t faces) { return static_cast<double>(f) / static_cast<double>(faces - 1); }

}  // namespace

std::string profile_csv_name(const ProfileRun& run) {
    std::string name = std::string("profiles_") + rh::short_name(run.model);
    if (!one_d(run)) name += "_eps" + io::shortest(run.eps);
    return name + ".csv";
}

std::vector<std::string> profile_columns(bool one_d_mode) {
    ProfileRun probe;
    probe.eps = one_d_mode ? std::nan("") : 1.0;
    std::vector<std::string> names = {"station", "x_m", "depth_m"};
    for (const Column& c : columns(probe, s1::LayerParams{})) names.push_back(c.csv);
    return names;
}

std::string profile_csv(const ProfileRun& run, const s1::LayerParams& layer) {
    const std::vector<Column> cols = columns(run, layer);
    std::string o = "# granvisc shallow " + std::string(one_d(run) ? "1d" : "quasi2d") + ", " +
                    rh::short_name(run.model) + (one_d(run) ? "" : ", eps = " + io::shortest(run.eps)) +
                    ": per station and face z = sigma h; u from the cell centres; ||D|| = sqrt(tr(D^2)/2) (eq. 8); "
                    "tau = 2 rho nu D (the stress is -p I + tau)\n";
    const std::vector<std::string> names = profile_columns(one_d(run));
    for (std::size_t k = 0; k < names.size(); ++k) o += (k ? "," : "") + names[k];
    o += '\n';
    for (std::size_t i = 0; i < run.stations.size(); ++i) {
        const s1::Station& st = (run.stations)[i];
        const std::size_t nf = st.u.size();
        for (std::size_t f = 0; f < nf; ++f) {
            o += std::to_string(i) + ',';
            io::append_shortest(o, st.x);
            o += ',';
            io::append_shortest(o, st.depth);
            for (const Column& c : cols) {
                o += ',';
                io::append_shortest(o, c.at(st, f, sigma_of(f, nf)));
            }
            o += '\n';
        }
    }
    return o;
}

io::Record profiles_record(const std::vector<ProfileRun>& runs, const s1::LayerParams& layer) {
    io::Record doc;
    doc.put("mode", runs.empty() || one_d(runs.front()) ? "1d" : "quasi2d");
    doc.put("norm", "||A|| = sqrt(tr(A^2)/2) (paper eq. 8)");
    doc.put("stress", "tau = 2 rho nu D, the deviatoric stress; the stress is -p I + tau (positive in tension)");
    doc.put("velocity", "u at the faces from the solver's cell centres (solver1d::face_velocities)");
    std::vector<io::Record> rs;
    for (const ProfileRun& run : runs) {
        const std::vector<Column> cols = columns(run, layer);
        io::Record r;
        r.put("model", rh::short_name(run.model));
        if (!one_d(run)) r.put("eps", run.eps, "1");
        r.put("csv", profile_csv_name(run));
        std::vector<io::Record> stations;
        for (const s1::Station& st : run.stations) {
            io::Record s;
            s.put("x", st.x, "m").put("depth", st.depth, "m");
            const std::size_t nf = st.u.size();
            for (const Column& c : cols) {
                std::vector<double> v(nf);
                for (std::size_t f = 0; f < nf; ++f) v[f] = c.at(st, f, sigma_of(f, nf));
                s.put(c.key, nlohmann::json(v), c.unit);
            }
            stations.push_back(s);
        }
        r.put("stations", stations);
        rs.push_back(r);
    }
    doc.put("runs", rs);
    return doc;
}

}  // namespace granvisc::shallow
