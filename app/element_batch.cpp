// granvisc element --batch: reads the table, checks each row, calls the batch evaluator (no
// physics here), writes the table of results and reports the bad rows.
//
// Input rows: Dxx Dyy Dzz Dxy Dxz Dyz [1/s], optionally p [Pa] (else --p for every row). Output
// columns: theta_deg, then per yield surface s: eta_s [Pa s], nu_s [m^2/s], tdev_norm_over_p_s
// and tdev_relative_to_dp_s [-], the names and numbers of `element --tensor --json`.
#include "element_batch.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <iostream>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "cli_common.hpp"
#include "provenance.hpp"
#include "granvisc/element/batch_eval.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/io/stream_file.hpp"
#include "granvisc/io/table.hpp"

namespace granvisc::app {

namespace {

namespace rh = granvisc::rheology;
namespace el = granvisc::element;
using nlohmann::json;

const std::vector<std::string> component_names = {"Dxx", "Dyy", "Dzz", "Dxy", "Dxz", "Dyz"};

rh::Surface surface_of(el::Model m) {
    switch (m) {
        case el::Model::vm: return rh::Surface::von_mises;
        case el::Model::mc: return rh::Surface::mohr_coulomb;
        case el::Model::mn: return rh::Surface::matsuoka_nakai;
        case el::Model::dp: return rh::Surface::drucker_prager;
        case el::Model::barodesy: break;
    }
    throw UsageError("effects.yield_surface: barodesy is not a viscosity: --batch evaluates vm, dp, mc, mn");
}

/// A header (CSV, or the fields of a structured .npy) must name the columns in granvisc's order.
void check_header(const io::Table& t, const std::string& what) {
    if (t.header.empty()) return;
    std::vector<std::string> want = component_names;
    if (t.header.size() == 7) want.push_back("p");
    if (t.header != want) {
        std::string got, exp;
        for (const auto& h : t.header) got += (got.empty() ? "" : ",") + h;
        for (const auto& h : want) exp += (exp.empty() ? "" : ",") + h;
        throw UsageError(what + ": columns '" + got + "': expected '" + exp + "'");
    }
}

std::string where(const io::BadRow& b) {
    std::string s = "row " + std::to_string(b.row + 1);
    if (b.line > 0) s += " (line " + std::to_string(b.line) + ")";
    return s;
}

/// The checks on a row that was read: finite components, a pressure >= 0, a yield stress for
/// von Mises. Returns what is wrong, or an empty string.
std::string row_problem(const double* v, std::size_t w, double p_default, bool vm_needs_p) {
    for (std::size_t k = 0; k < 6; ++k)
        if (!std::isfinite(v[k]))
            return component_names[k] + " = " + fmt(v[k]) + ": expected a finite strain rate [1/s]";
    const double p = w == 7 ? v[6] : p_default;
    if (w == 7 && !(std::isfinite(p) && p >= 0)) return "p = " + fmt(p) + ": expected a finite pressure >= 0 Pa";
    if (vm_needs_p && !(p > 0)) return "von Mises needs a yield stress > 0: p > 0 or --tau-y";
    return {};
}

}  // namespace

void run_element_batch(const el::Request& rq, const json& sc) {
    const bool as_json = scene::at(sc, "output.json").get<bool>();
    const bool force = scene::at(sc, "output.force").get<bool>();
    if (rq.auto_surface)
        throw UsageError(
            "effects.yield_surface: auto chooses per tensor: with --batch give the surfaces (vm, dp, mc, mn)");
    std::vector<rh::Surface> surfaces;
    for (el::Model m : rq.setup.models) surfaces.push_back(surface_of(m));
    if (as_json && rq.batch_out.empty())
        throw UsageError("output.json: with --batch the results go to stdout; give --out FILE for a JSON summary");
    if (!rq.batch_out.empty()) io::check_output_target("--out", rq.batch_out, io::TargetKind::file, force);

    const std::string what = rq.batch == "-" ? std::string("stdin") : rq.batch;
    std::unique_ptr<io::InputBytes> input;
    io::Table t;
    try {
        input = std::make_unique<io::InputBytes>(rq.batch);
        t = io::read_table(input->view(), what, {6, 7}, {"D", "p"});
    } catch (const std::invalid_argument& e) {
        throw UsageError("geometry.batch: " + std::string(e.what()));
    }
    check_header(t, what);
    if (t.format == io::TableFormat::npy && rq.batch_out.empty() && ::isatty(1) == 1)
        throw UsageError("output.out: a .npy result is binary: give --out FILE or redirect stdout");
    const std::size_t n = t.rows, w = t.width;

    // Every row checked before anything is written (--strict leaves no output); the bad ones in order.
    bool has_vm = false;
    for (auto s : surfaces) has_vm |= s == rh::Surface::von_mises;
    const bool vm_needs_p = has_vm && rq.setup.tau_y < 0;
    std::vector<io::BadRow> bad;
    {
        std::size_t next = 0;  // t.bad is in row order
        for (std::size_t i = 0; i < n; ++i) {
            if (next < t.bad.size() && t.bad[next].row == i) {
                bad.push_back(t.bad[next++]);
                continue;
            }
            std::string e = row_problem(t.values + i * w, w, rq.setup.p, vm_needs_p);
            if (!e.empty()) bad.push_back({i, t.line.empty() ? 0 : t.line[i], std::move(e)});
        }
    }
    if (rq.strict && !bad.empty())
        throw UsageError(what + ": " + where(bad.front()) + ": " + bad.front().error + " (--strict)");

    // The columns: theta_deg, then eta, nu, ||T_dev||/p, relative to DP per surface.
    std::vector<std::string> names = {"theta_deg"};
    json columns = json::array({{{"name", "theta_deg"}, {"unit", "deg"}, {"meaning", "Lode angle of D (eq. 12)"}}});
    for (el::Model m : rq.setup.models) {
        const std::string s = el::name(m);
        for (const auto& [col, unit, meaning] :
             {std::tuple<std::string, std::string, std::string>{"eta_", "Pa s",
                                                                "viscosity on the yield surface, uncapped"},
              {"nu_", "m^2/s", "eta / rho after the cap [nu_min, nu_max]"},
              {"tdev_norm_over_p_", "", "||T_dev|| / p, ||A|| = sqrt(tr(A^2)/2) (eq. 8)"},
              {"tdev_relative_to_dp_", "", "||T_dev|| relative to Drucker-Prager"}}) {
            names.push_back(col + s);
            columns.push_back({{"name", col + s}, {"unit", unit}, {"meaning", meaning}});
        }
    }

    // Chunk by chunk: the rows as tensors and pressures (a bad row evaluated as D = 0, p = 1 and
    // written as NaN), the evaluator, the rows of results appended to the output.
    const std::size_t cols = names.size(), chunk = 4096;
    const el::BatchEvaluator eval(surfaces, rq.setup.viscosity, rq.setup.tau_y);
    std::vector<rh::Sym3> d(chunk);
    std::vector<double> p(chunk), out(chunk * cols);
    std::vector<el::BatchSurfaceOut> so(surfaces.size());
    for (std::size_t k = 0; k < surfaces.size(); ++k) {
        double* base = out.data() + 1 + 4 * k;
        so[k] = {base, base + 1, base + 2, base + 3, cols};
    }
    io::OutputStream sink(rq.batch_out);
    std::string text = io::table_header_bytes(t.format, names, n);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::size_t next_bad = 0, traced = 0, first_traced = 0;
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
            p[i] = w == 7 ? v[6] : rq.setup.p;
            if (rh::trace(d[i]) != 0.0 && traced++ == 0) first_traced = i0 + i;
        }
        eval(d.data(), p.data(), 1, m, so.data(), out.data(), cols);
        for (std::size_t i = 0; i < m; ++i) out[i * cols] *= 180.0 / rh::pi;
        for (std::size_t b = bad_from; b < next_bad; ++b) std::fill_n(out.data() + (bad[b].row - i0) * cols, cols, nan);
        io::append_table_rows(t.format, names, m, out.data(), text);
        sink.write(text);
        text.clear();
    }
    if (n == 0) sink.write(text);

    // Reports on stderr: the bad rows by number (the first 20), the rows that had a trace.
    json bad_rows = json::array();
    for (std::size_t b = 0; b < bad.size(); ++b) {
        bad_rows.push_back({{"row", bad[b].row + 1}, {"line", bad[b].line}, {"error", bad[b].error}});
        if (b < 20) warn(what + ": " + where(bad[b]) + ": " + bad[b].error + ": its results are NaN");
    }
    if (bad.size() > 20)
        warn(what + ": " + std::to_string(bad.size() - 20) + " more bad rows (" + std::to_string(bad.size()) +
             " in all)");
    if (traced > 0)
        warn(what + ": " + std::to_string(traced) + " of " + std::to_string(n) +
             " tensors have a trace (the first: row " + std::to_string(first_traced + 1) +
             "): their deviator is used (incompressible flow, tr D = 0)");
    sink.commit();
    if (as_json) {
        json doc = {{"input", rq.batch == "-" ? "-" : rq.batch},
                    {"output", rq.batch_out},
                    {"format", io::to_string(t.format)},
                    {"rows", n},
                    {"bad_rows", bad_rows},
                    {"rows_with_trace", traced},
                    {"columns", columns},
                    {"norm", "||A|| = sqrt(tr(A^2)/2) (eq. 8)"},
                    {"vectorised", eval.vectorised()}};
        print_json(described(doc, "element-batch", sc));
    }
}

}  // namespace granvisc::app
