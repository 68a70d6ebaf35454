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

bool batch_vm_needs_p(const std::vector<rh::Surface>& surfaces, double tau_y) {
    return tau_y < 0 && std::find(surfaces.begin(), surfaces.end(), rh::Surface::von_mises) != surfaces.end();
}

bool batch_row_problem(const double* d, double p, bool p_per_row, bool vm_needs_p, BatchBadRow& out) {
    if (batch_row_ok(d, p, p_per_row, vm_needs_p)) return false;
    for (std::size_t k = 0; k < 6; ++k)
        if (!std::isfinite(d[k])) {
            out.kind = BadRowKind::strain_rate;
            out.error =
                batch_input_columns()[k] + " = " + io::significant(d[k]) + ": expected a finite strain rate [1/s]";
            return true;
        }
    if (p_per_row && !(std::isfinite(p) && p >= 0)) {
        out.kind = BadRowKind::pressure;
        out.error = "p = " + io::significant(p) + ": expected a finite pressure >= 0 Pa";
        return true;
    }
    if (vm_needs_p && !(p > 0)) {
        out.kind = BadRowKind::yield_stress;
        out.error = "von Mises needs a yield stress > 0: p > 0 or --tau-y";
        return true;
    }
    return false;
}

std::vector<BatchBadRow> batch_bad_rows(const io::Table& t, const Setup& setup,
                                        const std::vector<rh::Surface>& surfaces) {
    const bool vm_needs_p = batch_vm_needs_p(surfaces, setup.tau_y), p_per_row = t.width == 7;
    std::vector<BatchBadRow> bad;
    std::size_t next = 0;  // t.bad is in row order
    for (std::size_t i = 0; i < t.rows; ++i) {
        BatchBadRow b;
        b.row = i;
        b.line = t.line.empty() ? 0 : t.line[i];
        if (next < t.bad.size() && t.bad[next].row == i) {
            static_cast<io::BadRow&>(b) = t.bad[next++];
            bad.push_back(std::move(b));
            continue;
        }
        const double* v = t.values + i * t.width;
        if (batch_row_problem(v, p_per_row ? v[6] : setup.p, p_per_row, vm_needs_p, b)) bad.push_back(std::move(b));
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

BatchTableRun evaluate_batch_table(const io::Table& t, const std::vector<BatchBadRow>& bad, const Setup& setup,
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
            run.note_trace(d[i], i0 + i);
        }
        eval(d.data(), p.data(), 1, m, so.data(), out.data(), cols);
        for (std::size_t i = 0; i < m; ++i) out[i * cols] *= 180.0 / rh::pi;
        for (std::size_t b = bad_from; b < next_bad; ++b) std::fill_n(out.data() + (bad[b].row - i0) * cols, cols, nan);
        sink(out.data(), m);
    }
    return run;
}

namespace {
/// How batch_warnings names several rows of a kind: "7 rows with a non-finite strain rate".
const char* kind_rows(BadRowKind k) {
    switch (k) {
        case BadRowKind::unreadable: return "unreadable rows";
        case BadRowKind::strain_rate: return "rows with a non-finite strain rate";
        case BadRowKind::pressure: return "rows with a pressure that is not finite and >= 0";
        case BadRowKind::yield_stress: return "rows without a von Mises yield stress";
    }
    return "bad rows";
}
}  // namespace

std::vector<std::string> batch_warnings(const std::string& what, const std::vector<BatchBadRow>& bad,
                                        const BatchTableRun& run, std::size_t rows,
                                        const std::function<std::string(const io::BadRow&)>& place) {
    constexpr std::size_t shown = 5;  // places named per kind
    std::vector<std::string> out;
    std::vector<BadRowKind> kinds;  // in the order of their first rows
    for (const auto& b : bad)
        if (std::find(kinds.begin(), kinds.end(), b.kind) == kinds.end()) kinds.push_back(b.kind);
    for (BadRowKind kind : kinds) {
        std::vector<const BatchBadRow*> of;
        for (const auto& b : bad)
            if (b.kind == kind) of.push_back(&b);
        if (of.size() == 1) {
            out.push_back(what + ": " + place(*of[0]) + ": " + of[0]->error + ": its results are NaN");
            continue;
        }
        std::string places;
        for (std::size_t i = 0; i < of.size() && i < shown; ++i) places += (i ? ", " : "") + place(*of[i]);
        if (of.size() > shown) places += ", ... and " + std::to_string(of.size() - shown) + " more";
        out.push_back(what + ": " + std::to_string(of.size()) + " " + kind_rows(kind) + " (" + places +
                      "): their results are NaN; the first: " + of[0]->error);
    }
    if (run.rows_with_trace > 0) {
        io::BadRow first;
        first.row = run.first_with_trace;
        out.push_back(what + ": " + std::to_string(run.rows_with_trace) + " of " + std::to_string(rows) +
                      " tensors have a trace (the first: " + place(first) +
                      "): their deviator is used (incompressible flow, tr D = 0)");
    }
    return out;
}

std::string batch_strict_message(const std::string& what, const BatchBadRow& first,
                                 const std::function<std::string(const io::BadRow&)>& place,
                                 const std::string& strict) {
    return what + ": " + place(first) + ": " + first.error + " (" + strict + ")";
}

io::Record batch_summary_json(const std::string& input, const std::string& output, io::TableFormat format,
                              std::size_t rows, const std::vector<BatchBadRow>& bad, const BatchTableRun& run,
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
