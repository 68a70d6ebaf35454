// granvisc element --batch: reads the table, checks each row, calls the batch evaluator (no
// physics here), writes the table of results and reports the bad rows.
//
// Input rows: Dxx Dyy Dzz Dxy Dxz Dyz [1/s], optionally p [Pa] (else --p for every row). Output
// columns: theta_deg, then per yield surface s: eta_s [Pa s], nu_s [m^2/s], tdev_norm_over_p_s
// and tdev_relative_to_dp_s [-], the names and numbers of `element --tensor --json`.
#include "element_batch.hpp"

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "cli_common.hpp"
#include "granvisc/element/batch_eval.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/io/table.hpp"

namespace granvisc::app {

namespace {

namespace rh = granvisc::rheology;
namespace el = granvisc::element;
using nlohmann::json;

const std::vector<std::string> component_names = {"Dxx", "Dyy", "Dzz", "Dxy", "Dxz", "Dyz"};

std::string read_input(const std::string& path) {
    if (path == "-") {
        std::ostringstream s;
        s << std::cin.rdbuf();
        return s.str();
    }
    std::ifstream f(path, std::ios::binary);
    if (!f) throw UsageError("geometry.batch: cannot read '" + path + "'");
    std::string bytes;
    f.seekg(0, std::ios::end);
    const auto size = f.tellg();
    f.seekg(0, std::ios::beg);
    if (size > 0) {
        bytes.resize(static_cast<std::size_t>(size));
        f.read(bytes.data(), size);
    } else {
        bytes.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    }
    if (!f && !f.eof()) throw UsageError("geometry.batch: cannot read '" + path + "'");
    return bytes;
}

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

std::string where(const io::Table& t, std::size_t i) {
    std::string s = "row " + std::to_string(i + 1);
    if (t.line[i] > 0) s += " (line " + std::to_string(t.line[i]) + ")";
    return s;
}

}  // namespace

void run_element_batch(const el::Request& rq, const json& sc) {
    const bool as_json = scene::at(sc, "output.json").get<bool>();
    const bool force = scene::at(sc, "output.force").get<bool>();
    if (rq.auto_surface) throw UsageError("effects.yield_surface: auto chooses per tensor: with --batch give the surfaces (vm, dp, mc, mn)");
    std::vector<rh::Surface> surfaces;
    for (el::Model m : rq.setup.models) surfaces.push_back(surface_of(m));
    if (as_json && rq.batch_out.empty())
        throw UsageError("output.json: with --batch the results go to stdout; give --out FILE for a JSON summary");
    if (!rq.batch_out.empty()) io::check_output_target(rq.batch_out, force);

    const std::string what = rq.batch == "-" ? std::string("stdin") : rq.batch;
    io::Table t;
    try {
        t = io::read_table(read_input(rq.batch), what, {6, 7}, {"D", "p"});
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    check_header(t, what);
    const bool write_npy_to_terminal = t.format == io::TableFormat::npy && rq.batch_out.empty() && ::isatty(1) == 1;
    if (write_npy_to_terminal) throw UsageError("output.out: a .npy result is binary: give --out FILE or redirect stdout");
    const std::size_t n = t.rows(), w = t.width;

    // The rows as tensors and pressures; a bad row is evaluated as D = 0, p = 1 and written as NaN.
    std::vector<rh::Sym3> d(n);
    std::vector<double> p(n, rq.setup.p);
    const bool vm_from_p = rq.setup.tau_y < 0;
    bool has_vm = false;
    for (auto s : surfaces) has_vm |= s == rh::Surface::von_mises;
    std::size_t bad = 0, traced = 0, first_traced = 0;
    for (std::size_t i = 0; i < n; ++i) {
        std::string& err = t.row_error[i];
        const double* v = t.values.data() + i * w;
        if (err.empty())
            for (std::size_t k = 0; k < 6 && err.empty(); ++k)
                if (!std::isfinite(v[k])) err = component_names[k] + " = " + fmt(v[k]) + ": expected a finite strain rate [1/s]";
        if (err.empty() && w == 7 && !(std::isfinite(v[6]) && v[6] >= 0)) err = "p = " + fmt(v[6]) + ": expected a finite pressure >= 0 Pa";
        if (err.empty() && has_vm && vm_from_p && !((w == 7 ? v[6] : rq.setup.p) > 0))
            err = "von Mises needs a yield stress > 0: p > 0 or --tau-y";
        if (!err.empty()) {
            ++bad;
            if (rq.strict) throw UsageError(what + ": " + where(t, i) + ": " + err + " (--strict)");
            d[i] = rh::Sym3{};
            p[i] = 1.0;
            continue;
        }
        d[i] = rh::Sym3{v[0], v[1], v[2], v[3], v[4], v[5]};
        if (w == 7) p[i] = v[6];
        if (rh::trace(d[i]) != 0.0 && traced++ == 0) first_traced = i;
    }

    // The results, row after row: theta_deg, then eta, nu, ||T_dev||/p, relative to DP per surface.
    std::vector<std::string> names = {"theta_deg"};
    json columns = json::array({{{"name", "theta_deg"}, {"unit", "deg"}, {"meaning", "Lode angle of D (eq. 12)"}}});
    for (el::Model m : rq.setup.models) {
        const std::string s = el::name(m);
        for (const auto& [col, unit, meaning] :
             {std::tuple<std::string, std::string, std::string>{"eta_", "Pa s", "viscosity on the yield surface, uncapped"},
              {"nu_", "m^2/s", "eta / rho after the cap [nu_min, nu_max]"},
              {"tdev_norm_over_p_", "", "||T_dev|| / p, ||A|| = sqrt(tr(A^2)/2) (eq. 8)"},
              {"tdev_relative_to_dp_", "", "||T_dev|| relative to Drucker-Prager"}}) {
            names.push_back(col + s);
            columns.push_back({{"name", col + s}, {"unit", unit}, {"meaning", meaning}});
        }
    }
    const std::size_t cols = names.size();
    std::vector<double> out(n * cols);
    std::vector<el::BatchSurfaceOut> so(surfaces.size());
    for (std::size_t k = 0; k < surfaces.size(); ++k) {
        double* base = out.data() + 1 + 4 * k;
        so[k] = {base, base + 1, base + 2, base + 3, cols};
    }
    const el::BatchEvaluator eval(surfaces, rq.setup.viscosity, rq.setup.tau_y);
    eval(d.data(), p.data(), 1, n, so.data(), out.data(), cols);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < n; ++i) {
        out[i * cols] *= 180.0 / rh::pi;
        if (!t.row_error[i].empty())
            for (std::size_t c = 0; c < cols; ++c) out[i * cols + c] = nan;
    }

    // Reports on stderr: the bad rows by number (the first 20), the rows that had a trace.
    json bad_rows = json::array();
    std::size_t shown = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (t.row_error[i].empty()) continue;
        bad_rows.push_back({{"row", i + 1}, {"line", t.line[i]}, {"error", t.row_error[i]}});
        if (shown++ < 20) warn(what + ": " + where(t, i) + ": " + t.row_error[i] + ": its results are NaN");
    }
    if (shown > 20) warn(what + ": " + std::to_string(shown - 20) + " more bad rows (" + std::to_string(bad) + " in all)");
    if (traced > 0)
        warn(what + ": " + std::to_string(traced) + " of " + std::to_string(n) + " tensors have a trace (the first: " +
             where(t, first_traced) + "): their deviator is used (incompressible flow, tr D = 0)");

    const std::string bytes = io::table_bytes(t.format, names, n, out.data());
    if (rq.batch_out.empty()) {
        std::cout.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        std::cout.flush();
        if (!std::cout) throw ComputationError("cannot write the results to stdout");
    } else {
        io::write_file_atomic(rq.batch_out, bytes);
    }
    if (as_json) {
        json doc = {{"input", rq.batch == "-" ? "-" : rq.batch},
                    {"output", rq.batch_out},
                    {"format", io::to_string(t.format)},
                    {"rows", n},
                    {"bad_rows", bad_rows},
                    {"rows_with_trace", traced},
                    {"columns", columns},
                    {"norm", "||A|| = sqrt(tr(A^2)/2) (eq. 8)"},
                    {"vectorised", eval.vectorised()},
                    {"scene", sc}};
        print_json(doc);
    }
}

}  // namespace granvisc::app
