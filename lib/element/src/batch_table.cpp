#include "granvisc/element/batch_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <tuple>

#include "granvisc/element/batch_eval.hpp"
#include "granvisc/io/number.hpp"
#include "granvisc/rheology/registry.hpp"

namespace granvisc::element {

namespace rh = granvisc::rheology;
using nlohmann::json;

const std::vector<std::string>& batch_input_columns() {
    static const std::vector<std::string> names = {"Dxx", "Dyy", "Dzz", "Dxy", "Dxz", "Dyz"};
    return names;
}

std::vector<rh::Surface> batch_surfaces(const std::vector<Model>& models) {
    std::vector<rh::Surface> out;
    for (Model m : models) {
        if (m.is_barodesy())
            throw std::invalid_argument(std::string("effects.yield_surface: ") + barodesy_name +
                                        " is not a viscosity: --batch evaluates " +
                                        rh::join_names(rh::surface_names()));
        out.push_back(m.surface());
    }
    return out;
}

void check_batch_header(const io::Table& t, const std::string& what) {
    if (t.header.empty()) return;
    std::vector<std::string> want = batch_input_columns();
    if (t.header.size() == 7) want.push_back("p");
    if (t.header != want) {
        std::string got, exp;
        for (const auto& h : t.header) got += (got.empty() ? "" : ",") + h;
        for (const auto& h : want) exp += (exp.empty() ? "" : ",") + h;
        throw std::invalid_argument(what + ": columns '" + got + "': expected '" + exp + "'");
    }
}

std::string row_place(const io::BadRow& b) {
    std::string s = "row " + std::to_string(b.row + 1);
    if (b.line > 0) s += " (line " + std::to_string(b.line) + ")";
    return s;
}

namespace {
/// The checks on a row that was read; what is wrong, or an empty string.
std::string row_problem(const double* v, std::size_t w, double p_default, bool vm_needs_p) {
    for (std::size_t k = 0; k < 6; ++k)
        if (!std::isfinite(v[k]))
            return batch_input_columns()[k] + " = " + io::significant(v[k]) + ": expected a finite strain rate [1/s]";
    const double p = w == 7 ? v[6] : p_default;
    if (w == 7 && !(std::isfinite(p) && p >= 0))
        return "p = " + io::significant(p) + ": expected a finite pressure >= 0 Pa";
    if (vm_needs_p && !(p > 0)) return "von Mises needs a yield stress > 0: p > 0 or --tau-y";
    return {};
}
}  // namespace

std::vector<io::BadRow> batch_bad_rows(const io::Table& t, const Setup& setup,
                                       const std::vector<rh::Surface>& surfaces) {
    bool has_vm = false;
    for (auto s : surfaces) has_vm |= s == rh::Surface::von_mises;
    const bool vm_needs_p = has_vm && setup.tau_y < 0;
    std::vector<io::BadRow> bad;
    std::size_t next = 0;  // t.bad is in row order
    for (std::size_t i = 0; i < t.rows; ++i) {
        if (next < t.bad.size() && t.bad[next].row == i) {
            bad.push_back(t.bad[next++]);
            continue;
        }
        std::string e = row_problem(t.values + i * t.width, t.width, setup.p, vm_needs_p);
        if (!e.empty()) bad.push_back({i, t.line.empty() ? 0 : t.line[i], std::move(e)});
    }
    return bad;
}

std::vector<BatchColumn> batch_columns(const std::vector<Model>& models) {
    std::vector<BatchColumn> out = {{"theta_deg", "deg", "Lode angle of D (eq. 12)"}};
    for (Model m : models) {
        const std::string s = name(m);
        for (const auto& [col, unit, meaning] :
             {std::tuple<std::string, std::string, std::string>{"eta_", "Pa s",
                                                                "viscosity on the yield surface, uncapped"},
              {"nu_", "m^2/s", "eta / rho after the cap [nu_min, nu_max]"},
              {"tdev_norm_over_p_", "", "||T_dev|| / p, ||A|| = sqrt(tr(A^2)/2) (eq. 8)"},
              {"tdev_relative_to_dp_", "", "||T_dev|| relative to Drucker-Prager"}})
            out.push_back({col + s, unit, meaning});
    }
    return out;
}

std::vector<std::string> column_names(const std::vector<BatchColumn>& columns) {
    std::vector<std::string> out;
    for (const auto& c : columns) out.push_back(c.name);
    return out;
}

BatchTableRun evaluate_batch_table(const io::Table& t, const std::vector<io::BadRow>& bad, const Setup& setup,
                                   const std::vector<rh::Surface>& surfaces,
                                   const std::function<void(const double*, std::size_t)>& sink, std::size_t chunk) {
    // Chunk by chunk: the rows as tensors and pressures (a bad row evaluated as D = 0, p = 1 and
    // written as NaN), the evaluator, the rows of results handed on.
    const std::size_t n = t.rows, w = t.width, cols = 1 + 4 * surfaces.size();
    const BatchEvaluator eval(surfaces, setup.viscosity, setup.tau_y);
    std::vector<rh::Sym3> d(chunk);
    std::vector<double> p(chunk), out(chunk * cols);
    std::vector<BatchSurfaceOut> so(surfaces.size());
    for (std::size_t k = 0; k < surfaces.size(); ++k) {
        double* base = out.data() + 1 + 4 * k;
        so[k] = {base, base + 1, base + 2, base + 3, cols};
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    BatchTableRun run;
    run.vectorised = eval.vectorised();
    std::size_t next_bad = 0;
    for (std::size_t i0 = 0; i0 < n; i0 += chunk) {
        const std::size_t m = std::min(chunk, n - i0);
        const std::size_t bad_from = next_bad;
        for (std::size_t i = 0; i < m; ++i) {
            const double* v = t.values + (i0 + i) * w;
            if (next_bad < bad.size() && bad[next_bad].row == i0 + i) {
                ++next_bad;
                d[i] = rh::Sym3{};
                p[i] = 1.0;
                continue;
            }
            d[i] = rh::Sym3{v[0], v[1], v[2], v[3], v[4], v[5]};
            p[i] = w == 7 ? v[6] : setup.p;
            if (rh::trace(d[i]) != 0.0 && run.rows_with_trace++ == 0) run.first_with_trace = i0 + i;
        }
        eval(d.data(), p.data(), 1, m, so.data(), out.data(), cols);
        for (std::size_t i = 0; i < m; ++i) out[i * cols] *= 180.0 / rh::pi;
        for (std::size_t b = bad_from; b < next_bad; ++b) std::fill_n(out.data() + (bad[b].row - i0) * cols, cols, nan);
        sink(out.data(), m);
    }
    return run;
}

std::vector<std::string> batch_warnings(const std::string& what, const std::vector<io::BadRow>& bad,
                                        const BatchTableRun& run, std::size_t rows) {
    std::vector<std::string> out;
    for (std::size_t b = 0; b < bad.size() && b < 20; ++b)
        out.push_back(what + ": " + row_place(bad[b]) + ": " + bad[b].error + ": its results are NaN");
    if (bad.size() > 20)
        out.push_back(what + ": " + std::to_string(bad.size() - 20) + " more bad rows (" + std::to_string(bad.size()) +
                      " in all)");
    if (run.rows_with_trace > 0)
        out.push_back(what + ": " + std::to_string(run.rows_with_trace) + " of " + std::to_string(rows) +
                      " tensors have a trace (the first: row " + std::to_string(run.first_with_trace + 1) +
                      "): their deviator is used (incompressible flow, tr D = 0)");
    return out;
}

io::Record batch_summary_json(const std::string& input, const std::string& output, io::TableFormat format,
                              std::size_t rows, const std::vector<io::BadRow>& bad, const BatchTableRun& run,
                              const std::vector<BatchColumn>& columns) {
    std::vector<io::Record> bad_rows;
    for (const auto& b : bad)
        bad_rows.push_back(io::Record()
                               .count("row", static_cast<long long>(b.row + 1))
                               .count("line", static_cast<long long>(b.line))
                               .put("error", b.error));
    json cols = json::array();
    for (const auto& c : columns) cols.push_back({{"name", c.name}, {"unit", c.unit}, {"meaning", c.meaning}});
    io::Record d;
    d.put("input", input).put("output", output).put("format", io::to_string(format));
    d.count("rows", static_cast<long long>(rows)).put("bad_rows", bad_rows);
    d.count("rows_with_trace", static_cast<long long>(run.rows_with_trace)).put("columns", cols);
    d.put("norm", "||A|| = sqrt(tr(A^2)/2) (eq. 8)").put("vectorised", run.vectorised);
    return d;
}

}  // namespace granvisc::element
