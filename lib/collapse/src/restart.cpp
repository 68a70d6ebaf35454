// granvisc collapse: the restart state on disk (see restart.hpp).
//
// Each struct of the state is described once, by a visit(archive, struct) that names its fields;
// the same description writes (Saver) and reads (Loader) it.
#include "granvisc/collapse/restart.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "granvisc/io/document.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/io/quote.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace granvisc::collapse {

namespace {

constexpr const char* format_name = "granvisc-collapse-state";

std::uint64_t fnv1a64(const std::string& bytes) {
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : bytes) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

std::string hex(std::uint64_t v) {
    std::ostringstream s;
    s << std::hex << v;
    return s.str();
}

json number_json(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return v;
}

double json_number(const json& j) {
    if (j.is_string()) {
        const std::string s = j.get<std::string>();
        if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
        if (s == "inf") return INFINITY;
        if (s == "-inf") return -INFINITY;
        throw std::invalid_argument("a number expected, found '" + s + "'");
    }
    return j.get<double>();
}

// The structs of the state, each field named once.
template <class A>
void visit(A& a, axisym::Momentum::Guess& g) {
    a("increment", g.increment);
    a("dt", g.dt);
}
template <class A>
void visit(A& a, axisym::SolverState& s) {
    a("alpha", s.alpha);
    a("u", s.u);
    a("w", s.w);
    a("p", s.p);
    a("t", s.t);
    a("steps", s.steps);
    a("u_prev", s.u_prev);
    a("w_prev", s.w_prev);
    a("adv_u_prev", s.adv_u_prev);
    a("adv_w_prev", s.adv_w_prev);
    a("dt_prev", s.dt_prev);
    a("projected", s.projected);
    a("momentum_guess", s.momentum_guess);
}
template <class A>
void visit(A& a, axisym::StageTimes& t) {
    a("interface", t.interface);
    a("properties", t.properties);
    a("momentum", t.momentum);
    a("projection", t.projection);
    a("diagnostics", t.diagnostics);
}
template <class A>
void visit(A& a, axisym::ShearBands& b) {
    a("isochoric_area", b.isochoric_area);
    a("fast_area", b.fast_area);
}
template <class A>
void visit(A& a, axisym::RatioStats& r) {
    a("max", r.max);
    a("p99", r.p99);
    a("min", r.min);
    a("cells", r.cells);
}
template <class A>
void visit(A& a, axisym::StressRatios& r) {
    a("mc_dp", r.mc_dp);
    a("mn_dp", r.mn_dp);
}
template <class A>
void visit(A& a, axisym::WellPosedShares& w) {
    a("sand_cells", w.sand_cells);
    a("at_rest", w.at_rest);
    a("well_posed", w.well_posed);
    a("ill_posed", w.ill_posed);
    a("ill_posed_low", w.ill_posed_low);
    a("ill_posed_high", w.ill_posed_high);
    a("below_i1n", w.below_i1n);
    a("i_1n", w.i_1n);
    a("i_2n", w.i_2n);
    a("i_median", w.i_median);
    a("i_p99", w.i_p99);
}
template <class A>
void visit(A& a, axisym::DissipationHistogram& h) {
    a("edges_deg", h.edges_deg);
    a("energy", h.energy);
}
template <class A>
void visit(A& a, ProfileSnapshot& s) {
    a("t", s.t);
    a("label", s.label);
    a("h", s.h);
    a("runout", s.runout);
    a("final_height", s.final_height);
    a("bands", s.bands);
    a("ratios", s.ratios);
    a("well_posed", s.well_posed);
}
template <class A>
void visit(A& a, LodeField& l) {
    a("t", l.t);
    a("theta_deg", l.theta_deg);
    a("sand", l.sand);
    a("h", l.h);
}
template <class A>
void visit(A& a, RunResult& r) {
    a("model", r.model);
    a("status", r.status);
    a("status_message", r.status_message);
    a("runout", r.runout);
    a("final_height", r.final_height);
    a("volume_error", r.volume_error);
    a("sand_beyond_deposit", r.sand_beyond_deposit);
    a("max_alpha_excess", r.max_alpha_excess);
    a("steps", r.steps);
    a("rejected_steps", r.rejected_steps);
    a("transport_limited", r.transport_limited);
    a("dt_mean", r.dt_mean);
    a("dt_min", r.dt_min);
    a("dt_max", r.dt_max);
    a("dt_limit_mostly", r.dt_limit_mostly);
    a("max_courant", r.max_courant);
    a("wall_s", r.wall_s);
    a("momentum_iterations", r.momentum_iterations);
    a("pressure_iterations", r.pressure_iterations);
    a("stage_times", r.stage_times);
    a("t_end_reached", r.t_end_reached);
    a("snapshots", r.snapshots);
    a("dissipation", r.dissipation);
    a("dissipation_fraction_lode_5deg", r.dissipation_fraction_lode_5deg);
    a("lode", r.lode);
    a("r", r.r);
    a("h_final", r.h_final);
    a("r_start", r.r_start);
}
template <class A>
void visit(A& a, RunState& s) {
    a("solver", s.solver);
    a("result", s.result);
    a("next_output", s.next_output);
    a("dt", s.dt);
    a("dt_prev", s.dt_prev);
    a("dt_sum", s.dt_sum);
    a("v0", s.v0);
    a("lands", s.lands);
    a("limits", s.limits);
    a("wall_s", s.wall_s);
}
template <class A>
void visit(A& a, axisym::PvdEntry& e) {
    a("t", e.t);
    a("file", e.file);
}

/// Writes a struct's fields: scalars into the JSON node, arrays into the binary.
class Saver {
public:
    Saver(json& node, std::string& bin) : node_(node), bin_(bin) {}
    void operator()(const char* k, double& v) { node_[k] = number_json(v); }
    void operator()(const char* k, long& v) { node_[k] = v; }
    void operator()(const char* k, int& v) { node_[k] = v; }
    void operator()(const char* k, bool& v) { node_[k] = v; }
    void operator()(const char* k, std::string& v) { node_[k] = v; }
    void operator()(const char* k, std::map<std::string, long>& v) { node_[k] = v; }
    void operator()(const char* k, RunStatus& v) { node_[k] = rheology::name_of(v); }
    void operator()(const char* k, std::vector<double>& v) {
        node_[k] = {{"at", bin_.size() / sizeof(double)}, {"n", v.size()}};
        bin_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
    }
    void operator()(const char* k, std::vector<char>& v) {
        std::vector<double> d(v.begin(), v.end());
        (*this)(k, d);
    }
    template <class T>
    void operator()(const char* k, std::optional<T>& v) {
        if (!v) node_[k] = nullptr;
        else (*this)(k, *v);
    }
    template <class T>
    void operator()(const char* k, std::vector<T>& v) {
        json& list = node_[k] = json::array();
        for (T& x : v) {
            list.push_back(json::object());
            Saver sub(list.back(), bin_);
            visit(sub, x);
        }
    }
    template <class T>
    void operator()(const char* k, T& v) {
        node_[k] = json::object();
        Saver sub(node_[k], bin_);
        visit(sub, v);
    }

private:
    json& node_;
    std::string& bin_;
};

/// Reads them back (the binary checked against its size and checksum before).
class Loader {
public:
    Loader(const json& node, const std::string& bin) : node_(node), bin_(bin) {}
    void operator()(const char* k, double& v) { v = json_number(node_.at(k)); }
    void operator()(const char* k, long& v) { v = node_.at(k).get<long>(); }
    void operator()(const char* k, int& v) { v = node_.at(k).get<int>(); }
    void operator()(const char* k, bool& v) { v = node_.at(k).get<bool>(); }
    void operator()(const char* k, std::string& v) { v = node_.at(k).get<std::string>(); }
    void operator()(const char* k, std::map<std::string, long>& v) {
        v = node_.at(k).get<std::map<std::string, long>>();
    }
    void operator()(const char* k, RunStatus& v) { v = rheology::from_name<RunStatus>(node_.at(k).get<std::string>()); }
    void operator()(const char* k, std::vector<double>& v) {
        const json& a = node_.at(k);
        const auto at = a.at("at").get<std::size_t>(), n = a.at("n").get<std::size_t>();
        if ((at + n) * sizeof(double) > bin_.size()) throw std::invalid_argument(std::string(k) + " beyond the binary");
        v.resize(n);
        if (n > 0) std::memcpy(v.data(), bin_.data() + at * sizeof(double), n * sizeof(double));
    }
    void operator()(const char* k, std::vector<char>& v) {
        std::vector<double> d;
        (*this)(k, d);
        v.assign(d.begin(), d.end());
    }
    template <class T>
    void operator()(const char* k, std::optional<T>& v) {
        if (node_.at(k).is_null()) v.reset();
        else (*this)(k, v.emplace());
    }
    template <class T>
    void operator()(const char* k, std::vector<T>& v) {
        const json& list = node_.at(k);
        v.assign(list.size(), T{});
        for (std::size_t i = 0; i < v.size(); ++i) {
            Loader sub(list[i], bin_);
            visit(sub, v[i]);
        }
    }
    template <class T>
    void operator()(const char* k, T& v) {
        Loader sub(node_.at(k), bin_);
        visit(sub, v);
    }

private:
    const json& node_;
    const std::string& bin_;
};

std::string read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) return {};
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string bin_name() {
    static std::atomic<unsigned> counter{0};
    return "state-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".bin";
}

}  // namespace

void write_state(const fs::path& dir, const StudyState& s_in) {
    StudyState s = s_in;  // the visitors take references
    fs::create_directories(dir);
    json study = json::object();
    std::string bin;
    Saver save(study, bin);
    save("finished", s.finished);
    if (s.current) save("current", *s.current);
    json series = json::object();
    for (auto& [model, entries] : s.series) {
        Saver sub(series, bin);
        sub(model.c_str(), entries);
    }
    study["series"] = series;
    study["nonfinite"] = s.nonfinite;
    study["files"] = s.files;
    const std::string name = bin_name();
    io::write_file_atomic(dir / name, bin);
    json head = {{"format", format_name},
                 {"version", state_format_version},
                 {"granvisc", io::provenance()},
                 {"scene", s.scene},
                 {"binary", {{"file", name}, {"bytes", bin.size()}, {"fnv1a64", hex(fnv1a64(bin))}}},
                 {"study", study}};
    io::write_file_atomic(dir / "state.json", head.dump(1) + "\n");
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string f = it->path().filename().string();  // older binaries, a killed write's temporaries
        if (f != name && f != "state.json" && f.rfind("state", 0) == 0 && it->is_regular_file())
            fs::remove(it->path(), ec);
    }
}

StudyState read_state(const fs::path& dir, const std::string& shown) {
    const std::string named = "--resume " + io::quote(shown) + ": ";
    const std::string text = read_bytes(dir / "state.json");
    if (text.empty())
        throw std::invalid_argument(named + "no restart state in " + io::quote(dir.string(), 4096) +
                                    ": expected the folder of a collapse run stopped or killed before its end");
    json head;
    try {
        head = json::parse(text);
    } catch (const json::exception&) {
        throw std::invalid_argument(named + io::quote((dir / "state.json").string(), 4096) +
                                    " is not JSON: expected a restart state");
    }
    if (!head.is_object() || head.value("format", std::string()) != format_name)
        throw std::invalid_argument(named + io::quote((dir / "state.json").string(), 4096) + " is no " + format_name +
                                    ": expected a collapse run's restart state");
    const int version = head.value("version", -1);
    if (version != state_format_version)
        throw std::invalid_argument(named + "a restart state of format version " + std::to_string(version) +
                                    ": expected version " + std::to_string(state_format_version) + " (granvisc " +
                                    io::provenance().value("version", std::string("?")) + ")");
    try {
        const json& b = head.at("binary");
        const std::string bin = read_bytes(dir / b.at("file").get<std::string>());
        if (bin.size() != b.at("bytes").get<std::size_t>() || hex(fnv1a64(bin)) != b.at("fnv1a64").get<std::string>())
            throw std::invalid_argument("its binary " + b.at("file").get<std::string>() +
                                        " is missing or does not match its size and checksum");
        StudyState s;
        s.scene = head.at("scene");
        const json& study = head.at("study");
        Loader load(study, bin);
        load("finished", s.finished);
        if (study.contains("current")) {
            s.current.emplace();
            load("current", *s.current);
        }
        for (const auto& [model, entries] : study.at("series").items()) {
            Loader sub(study.at("series"), bin);
            sub(model.c_str(), s.series[model]);
        }
        s.nonfinite = study.at("nonfinite");
        s.files = study.at("files").get<std::vector<std::string>>();
        s.written_by = head.at("granvisc");
        return s;
    } catch (const std::exception& e) {
        throw std::invalid_argument(named + "the restart state in " + io::quote(dir.string(), 4096) + " is damaged (" +
                                    e.what() + "): expected a whole state");
    }
}

fs::path state_folder(const fs::path& folder) { return folder / "restart"; }

void remove_state(const fs::path& folder) {
    std::error_code ec;
    fs::remove_all(state_folder(folder), ec);
}

std::vector<std::string> folder_files(const fs::path& folder) {
    std::vector<std::string> out;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::path rel = it->path().lexically_relative(folder);
        if (*rel.begin() == "restart") {
            if (it->is_directory()) it.disable_recursion_pending();
            continue;
        }
        if (it->is_regular_file()) out.push_back(rel.generic_string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

void keep_only(const fs::path& folder, const std::vector<std::string>& keep) {
    for (const std::string& f : folder_files(folder))
        if (!std::binary_search(keep.begin(), keep.end(), f)) fs::remove(folder / f);
}

fs::path resumable_folder(const std::string& dir) {
    const std::string named = "--resume " + io::quote(dir) + ": ";
    std::string d = dir;
    while (d.size() > 1 && d.back() == '/') d.pop_back();
    const fs::path p(d);
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
        if (fs::exists(p / "restart" / "state.json", ec)) return p;
        if (fs::exists(p / "summary.json", ec))
            throw std::invalid_argument(named +
                                        "a finished run (its summary, no restart state): expected a run "
                                        "stopped or killed before its end");
        throw std::invalid_argument(named + "no restart state in it: expected the --out folder of a collapse run");
    }
    if (fs::exists(p, ec)) throw std::invalid_argument(named + "not a folder: expected a collapse run's --out folder");
    fs::path best;
    fs::file_time_type newest{};
    for (const fs::path& s : io::stale_staging_folders(p)) {
        const fs::path st = s / "restart" / "state.json";
        if (!fs::exists(st, ec)) continue;
        const auto t = fs::last_write_time(st, ec);
        if (best.empty() || t > newest) {
            best = s;
            newest = t;
        }
    }
    if (best.empty())
        throw std::invalid_argument(named +
                                    "no such folder, and no staging folder of a killed run beside it with a "
                                    "restart state: expected a collapse run's --out folder");
    return best;
}

}  // namespace granvisc::collapse
