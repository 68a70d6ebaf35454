// granvisc element: the element test of paper section 3 for any strain-rate tensor.
//
// Parses options, calls granvisc::element, prints text (default) or one JSON document (--json),
// and draws Fig. 3 (the yield surfaces in the deviatoric plane) with --svg. No physics here.
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "element_batch.hpp"
#include "element_figure.hpp"
#include "provenance.hpp"
#include "granvisc/element/element_scene.hpp"
#include "scene_cli.hpp"
#include "granvisc/element/element.hpp"
#include "granvisc/io/files.hpp"
#include "subcommands.hpp"

namespace granvisc::app {

namespace {

namespace rh = granvisc::rheology;
namespace el = granvisc::element;
using nlohmann::json;

/// The tensor of the scene as a 3x3 array (6 components: symmetric).
void tensor_matrix(const std::vector<double>& v, double l[3][3]) {
    if (v.size() == 6) {
        const double m[3][3] = {{v[0], v[3], v[4]}, {v[3], v[1], v[5]}, {v[4], v[5], v[2]}};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) l[i][j] = m[i][j];
        return;
    }
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) l[i][j] = v[static_cast<std::size_t>(3 * i + j)];
}

/// auto: the simplest surface accurate enough for this tensor's Lode angle.
scene::SurfaceChoice choose_for(const el::Report& r, const el::Request& rq) {
    const double mu = std::sin(rq.setup.viscosity.friction.phi);
    return scene::choose_surface(r.tensor.theta, mu, rq.auto_tolerance, "the Lode angle of this tensor",
                                 rq.setup.viscosity.mn_calibration);
}

el::Model model_of(rh::Surface s) { return el::model_from_name(rh::short_name(s)); }

json sym_json(const rh::Sym3& a) {
    json rows = json::array();
    for (int i = 0; i < 3; ++i) {
        json row = json::array();
        for (int j = 0; j < 3; ++j) row.push_back(rh::component(a, i, j));
        rows.push_back(row);
    }
    return rows;
}

json report_json(const el::Report& r) {
    const el::TensorInfo& t = r.tensor;
    json doc;
    doc["tensor"] = {{"D", sym_json(t.d)},
                     {"norm", t.norm},
                     {"I1", t.i1},
                     {"I2", t.i2},
                     {"I3", t.i3},
                     {"lode_angle_deg", t.theta * 180.0 / rh::pi},
                     {"deformation", rh::to_string(t.type)},
                     {"trace_removed", t.trace_removed},
                     {"skew_norm_removed", t.skew_norm}};
    doc["phi_deg"] = r.phi * 180.0 / rh::pi;
    doc["p"] = r.p;
    doc["at_rest"] = r.at_rest;
    doc["norm"] = "||A|| = sqrt(tr(A^2)/2) (eq. 8)";
    json results = json::array();
    for (const auto& m : r.results) {
        json j = {{"model", el::name(m.model)},
                  {"eta", number_or_null(m.eta)},
                  {"eta_normD_over_p", number_or_null(m.eta_normd_over_p)},
                  {"tdev_norm_over_p", number_or_null(m.tdev_norm_over_p)},
                  {"tdev_relative_to_dp", number_or_null(m.tdev_relative_to_dp)},
                  {"t_norm_over_p", number_or_null(m.t_norm_over_p)},
                  {"t_table1_over_p", number_or_null(m.t_paper_over_p)},
                  {"t_table1_relative_to_dp", number_or_null(m.t_paper_relative_to_dp)},
                  {"T", sym_json(m.t)},
                  {"yield_residual", number_or_null(m.yield_residual)},
                  {"nu", number_or_null(m.nu)},
                  {"nu_clipped", m.nu_clipped},
                  {"mu", m.mu}};
        if (m.model == el::Model::barodesy) {
            j["mn_yield_residual"] = number_or_null(m.mn_residual);
            j["non_alignment_deg"] = number_or_null(m.non_alignment * 180.0 / rh::pi);
        } else if (std::isfinite(m.non_alignment)) {
            j["flow_rule_angle_deg"] = m.non_alignment * 180.0 / rh::pi;
        }
        results.push_back(j);
    }
    doc["results"] = results;
    return doc;
}

std::string tensor_rows(const rh::Sym3& a, const std::string& indent) {
    std::ostringstream o;
    for (int i = 0; i < 3; ++i) {
        o << indent << "[";
        for (int j = 0; j < 3; ++j) {
            char b[32];
            std::snprintf(b, sizeof b, " %12.6g", rh::component(a, i, j));
            o << b;
        }
        o << " ]\n";
    }
    return o.str();
}

std::string cell(double v, int width, int digits = 4) {
    std::string s = std::isfinite(v) ? fmt(v, digits) : "-";
    if (static_cast<int>(s.size()) < width) s = std::string(static_cast<std::size_t>(width) - s.size(), ' ') + s;
    return s;
}

void print_report_text(const el::Report& r, const el::Setup& s) {
    const el::TensorInfo& t = r.tensor;
    std::cout << "Strain rate D [1/s] used (symmetric, deviatoric):\n" << tensor_rows(t.d, "  ");
    std::cout << "  ||D|| = " << fmt(t.norm) << " 1/s  (||A|| = sqrt(tr(A^2)/2), eq. 8)\n"
              << "  I1 = " << fmt(t.i1) << "  I2 = " << fmt(t.i2) << "  I3 = " << fmt(t.i3) << "\n"
              << "  Lode angle = " << fmt(t.theta * 180 / rh::pi, 8) << " deg: " << rh::to_string(t.type) << "\n"
              << "phi = " << fmt(r.phi * 180 / rh::pi) << " deg, p = " << fmt(r.p)
              << " Pa, rho = " << fmt(s.viscosity.rho) << " kg/m^3, nu cap [" << fmt(s.viscosity.nu_min) << ", "
              << fmt(s.viscosity.nu_max) << "] m^2/s\n\n";
    std::cout << "model            eta [Pa s] eta|D|/p |Tdev|/p  rel.DP  |T|/p eq.8 |Tdev-p/3 I|/p rel.DP  residual  "
                 "nu [m^2/s] capped\n";
    for (const auto& m : r.results) {
        std::string nm = el::long_name(m.model);
        nm.resize(16, ' ');
        std::cout << nm << cell(m.eta, 10) << cell(m.eta_normd_over_p, 9) << cell(m.tdev_norm_over_p, 9)
                  << cell(m.tdev_relative_to_dp, 8) << cell(m.t_norm_over_p, 11) << cell(m.t_paper_over_p, 14)
                  << cell(m.t_paper_relative_to_dp, 7) << cell(m.yield_residual, 10, 2) << cell(m.nu, 11)
                  << (m.model == el::Model::barodesy ? "      -" : (m.nu_clipped ? "    yes" : "     no")) << "\n";
    }
    std::cout << "\nStress T = 2 eta D - p I [Pa] (tension positive):\n";
    for (const auto& m : r.results) {
        std::cout << "  " << el::long_name(m.model);
        if (m.model == el::Model::barodesy)
            std::cout << " (critical state, eqs. 17-19; not aligned with D by "
                      << fmt(m.non_alignment * 180 / rh::pi, 4) << " deg; in the MN yield function: residual "
                      << fmt(m.mn_residual, 3) << ")";
        else if (std::isfinite(m.non_alignment) && m.model == el::Model::mn)
            std::cout << " (associated flow rule, eq. 20, would deviate from D by "
                      << fmt(m.non_alignment * 180 / rh::pi, 4) << " deg)";
        std::cout << ":\n" << tensor_rows(m.t, "    ");
    }
    if (r.at_rest) std::cout << "\nAt rest: the stress is hydrostatic (inside every yield surface) and nu = nu_max.\n";
}

void print_table1_text(const std::vector<el::Report>& rows) {
    std::cout
        << "Table 1 of Rauter, Barker & Fellin (2020): element test, phi = " << fmt(rows.front().phi * 180 / rh::pi)
        << " deg, p = " << fmt(rows.front().p) << " Pa\n"
        << "Norm ||A|| = sqrt(tr(A^2)/2) (eq. 8). '|T|/p Table 1' is ||T_dev - (p/3) I||/p, which reproduces the\n"
        << "paper's ||T||/p column; '|T|/p eq.8' applies eq. 8 to T = T_dev - p I.\n\n"
        << "  D/|D| (x, y, z)          theta  model  eta|D|/p  |Tdev|/p  rel.  |T|/p Table 1  rel.  |T|/p eq.8  "
           "residual\n";
    for (const auto& r : rows) {
        bool first = true;
        for (const auto& m : r.results) {
            char lead[64];
            if (first)
                std::snprintf(lead, sizeof lead, "  %7.3f %7.3f %7.3f  %6.1f", r.tensor.d.xx / r.tensor.norm,
                              r.tensor.d.yy / r.tensor.norm, r.tensor.d.zz / r.tensor.norm,
                              r.tensor.theta * 180 / rh::pi);
            else std::snprintf(lead, sizeof lead, "  %31s", "");
            char line[256];
            std::snprintf(line, sizeof line, "%s  %-5s %9.3f %9.3f %5.2f %14.3f %5.3f %11.3f %9.1e\n", lead,
                          el::name(m.model), m.eta_normd_over_p, m.tdev_norm_over_p, m.tdev_relative_to_dp,
                          m.t_paper_over_p, m.t_paper_relative_to_dp, m.t_norm_over_p, m.yield_residual);
            std::cout << line;
            first = false;
        }
    }
    std::cout << "\nNote: the paper prints ||T_dev||/p = 0.756 (1.27) for MN in triaxial compression; its own "
                 "eta/||D|| = 0.380\n"
                 "and ||T||/p = 0.862 in the same row both follow from 0.760, the value on the MN yield surface "
                 "(residual above).\n";
}

/// Evaluate one tensor; with auto, add the chosen surface (once) and record the choice.
el::Report evaluate_with_auto(const el::Request& rq, const std::function<el::Report(const el::Setup&)>& eval,
                              json& choice) {
    el::Report r =
        eval(rq.setup.models.empty() ? el::Setup{rq.setup.p, {el::Model::dp}, rq.setup.viscosity, rq.setup.tau_y}
                                     : rq.setup);
    if (!rq.auto_surface) return r;
    const scene::SurfaceChoice ch = choose_for(r, rq);
    el::Setup s = rq.setup;
    const el::Model m = model_of(ch.surface);
    bool present = false;
    for (auto x : s.models) present |= x == m;
    if (!present) s.models.push_back(m);
    r = eval(s);
    choice = {{"chosen", el::name(m)},
              {"reason", ch.reason},
              {"lode_bound_deg", ch.theta_max * 180 / rh::pi},
              {"stress_error_mc_vs_dp", ch.stress_error_mc},
              {"stress_error_mn_vs_dp", ch.stress_error_mn},
              {"tolerance", ch.tolerance}};
    return r;
}

void run_element(SceneCli& cli) {
    read_actions(cli);
    if (cli.keys) {  // the schema alone: no scene needed
        scene_info_requested(el::scene_schema(), cli, nullptr);
        return;
    }
    const json sc = resolve_scene(el::scene_schema(), cli);
    if (scene_info_requested(el::scene_schema(), cli, sc)) return;
    const el::Request rq = el::request_from_scene(sc);
    warn_if_low_branch_ill_posed(rq.setup.viscosity.friction);
    {
        el::Setup check = rq.setup;  // "auto" alone: the surfaces are chosen per tensor
        if (check.models.empty()) check.models = {el::Model::dp};
        check.validate();
    }
    if (!rq.batch.empty()) {
        run_element_batch(rq, sc);
        return;
    }
    const bool as_json = scene::at(sc, "output.json").get<bool>();
    const bool force = scene::at(sc, "output.force").get<bool>();
    const json& svg_key = scene::at(sc, "output.svg");
    const std::string svg =
        svg_key.is_null()
            ? ""
            : io::check_output_target("--svg", svg_key.get<std::string>(), io::TargetKind::file, force).string();
    if (dry_run_stop(cli.dry_run)) return;

    json doc;
    std::vector<el::Report> reports;
    if (!rq.tensor.empty()) {
        double l[3][3] = {};
        tensor_matrix(rq.tensor, l);
        json choice;
        reports.push_back(evaluate_with_auto(
            rq, [&](const el::Setup& s) { return el::evaluate(l, s); }, choice));
        for (const auto& w : reports.back().warnings) warn(w);
        doc = report_json(reports.back());
        if (!choice.is_null()) doc["auto"] = choice;
        if (!as_json) {
            print_report_text(reports.back(), rq.setup);
            if (!choice.is_null())
                std::cout << "\nauto: " << choice["chosen"].get<std::string>() << ": "
                          << choice["reason"].get<std::string>() << "\n";
        }
    } else if (rq.table1) {
        json rows = json::array();
        for (const auto& d : el::table1_tensors()) {
            json choice;
            reports.push_back(evaluate_with_auto(
                rq, [&](const el::Setup& s) { return el::evaluate(d, s); }, choice));
            rows.push_back(report_json(reports.back()));
            if (!choice.is_null()) rows.back()["auto"] = choice;
        }
        doc["rows"] = rows;
        if (!as_json) print_table1_text(reports);
    } else if (rq.lode_sweep > 0) {
        const auto sweep = el::lode_sweep(rq.lode_sweep, rq.setup);
        json pts = json::array();
        for (const auto& pt : sweep) {
            json j = {{"theta_deg", pt.theta * 180 / rh::pi}};
            for (std::size_t k = 0; k < rq.setup.models.size(); ++k)
                j[el::name(rq.setup.models[k])] = number_or_null(pt.radius[k]);
            pts.push_back(j);
        }
        doc = {{"phi_deg", rq.setup.viscosity.friction.phi * 180 / rh::pi},
               {"quantity", "||T_dev||/p at the Lode angle of D (aligned models)"},
               {"lode_sweep", pts}};
        if (!as_json) {
            std::cout << "Deviatoric radius ||T_dev||/p (||A|| = sqrt(tr(A^2)/2)) against the Lode angle, phi = "
                      << fmt(rq.setup.viscosity.friction.phi * 180 / rh::pi) << " deg\n";
            std::cout << "  theta [deg]";
            for (auto m : rq.setup.models) {
                std::string nm = el::name(m);
                std::cout << "  " << std::string(nm.size() < 10 ? 10 - nm.size() : 0, ' ') << nm;
            }
            std::cout << "\n";
            for (const auto& pt : sweep) {
                std::cout << cell(pt.theta * 180 / rh::pi, 13, 6);
                for (double y : pt.radius) std::cout << "  " << cell(y, 10, 6);
                std::cout << "\n";
            }
        }
    }
    if (!svg.empty()) {
        el::Setup fig = rq.setup;
        if (fig.models.empty()) fig.models = {el::Model::dp, el::Model::mc, el::Model::mn};
        io::write_file_atomic(svg, deviatoric_plane_svg(fig, reports));
        if (!as_json) std::cout << "\nWrote " << svg << " (Fig. 3: the yield surfaces in the deviatoric plane)\n";
    }
    if (as_json) {
        doc["effects"] = {{"models", scene::at(sc, "effects.yield_surface")},
                          {"friction_law", rh::to_string(rq.setup.viscosity.friction.law)},
                          {"mn_calibration", scene::at(sc, "effects.mn_calibration")},
                          {"viscosity_cap", {rq.setup.viscosity.nu_min, rq.setup.viscosity.nu_max}}};
        if (rq.setup.viscosity.friction.law == rh::FrictionLaw::mu_i_regularised)
            doc["effects"]["i_1n"] = rq.setup.viscosity.friction.i_1n;  // given, or the lower root of C(I)
        print_json(described(doc, "element", sc));
    }
}

}  // namespace

void setup_element(CLI::App& app) {
    auto cli = std::make_shared<SceneCli>();
    CLI::App* sub = app.add_subcommand(
        "element",
        "Element test (paper section 3): viscosity and stress of each yield surface for a strain-rate tensor.");
    add_scene_options(sub, el::scene_schema(), *cli);
    sub->footer(
        "Examples:\n"
        "  granvisc element --table1\n"
        "  granvisc element --tensor \"-2 1 1 0 0 0\" --models dp,mc,mn,barodesy\n"
        "  granvisc element --tensor \"0 0 0 0 0.5 0\" --p 1000 --json      (simple shear du/dz = 1 1/s)\n"
        "  granvisc element --tensor \"-1.155,0.577,0.577,0,0,0\"            (rounded input: trace removed, warned)\n"
        "  granvisc element --lode-sweep 61 --svg fig3.svg\n"
        "  granvisc element --batch tensors.npy --out results.npy   (rows Dxx Dyy Dzz Dxy Dxz Dyz [p])\n"
        "Sign convention: strain rate positive in extension, stress positive in tension, p positive in\n"
        "compression; Lode angle -30 deg in triaxial compression (one negative, two positive rates).");
    sub->callback([cli] { run_element(*cli); });
}

}  // namespace granvisc::app
