// granvisc element: the element test of paper section 3 for any strain-rate tensor.
//
// Parses options, calls granvisc::element, prints text (default) or one JSON document (--json),
// and draws Fig. 3 (the yield surfaces in the deviatoric plane) with --svg. No physics here.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "element_figure.hpp"
#include "granvisc/element/element.hpp"
#include "granvisc/io/files.hpp"
#include "subcommands.hpp"

namespace granvisc::app {

namespace {

namespace rh = granvisc::rheology;
namespace el = granvisc::element;
using nlohmann::json;

struct ElementOptions {
    std::string tensor;          // "Dxx Dyy Dzz Dxy Dxz Dyz" or 9 row-major components
    bool table1 = false;
    int lode_sweep = 0;
    std::string svg;
    bool json = false;
    bool force = false;
    double phi_deg = 36.5;
    double p = 1.0;
    double rho = 1430.0;
    std::string models = "dp,mc,mn";
    std::string mn_calibration = "isochoric";
    std::string friction = "constant";
    double grain_diameter = 0.5e-3, rho_s = 2500.0, mu_s = 0.382, mu_2 = 0.643, i_0 = 0.279;
    double mu_d = 0.557, mu_inf = 0.05, alpha_reg = 1.9, i_1n = 0.0;
    double nu_min = 1e-5, nu_max = 1.0;
    double tau_y = -1.0;
    double strain_rate_floor = 0.0;
};

/// The tensor given on the command line as a 3x3 array (6 components: symmetric).
void parse_tensor(const std::string& text, double l[3][3]) {
    const std::vector<std::string> parts = split_list(text);
    std::vector<double> v;
    for (const auto& s : parts) v.push_back(parse_finite(s, "--tensor component"));
    if (v.size() == 6) {
        const double m[3][3] = {{v[0], v[3], v[4]}, {v[3], v[1], v[5]}, {v[4], v[5], v[2]}};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) l[i][j] = m[i][j];
        return;
    }
    if (v.size() == 9) {
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) l[i][j] = v[static_cast<std::size_t>(3 * i + j)];
        return;
    }
    throw UsageError("--tensor '" + text + "' has " + std::to_string(v.size()) +
                     " numbers: expected 6 (Dxx Dyy Dzz Dxy Dxz Dyz) or 9 (row-major)");
}

el::Setup make_setup(const ElementOptions& o) {
    el::Setup s;
    if (!std::isfinite(o.phi_deg) || !(o.phi_deg > 0 && o.phi_deg < 90))
        throw UsageError("--phi " + fmt(o.phi_deg) + ": expected a friction angle in (0, 90) deg");
    if (!std::isfinite(o.p) || o.p < 0) throw UsageError("--p " + fmt(o.p) + ": expected a pressure >= 0 Pa");
    s.p = o.p;
    s.models.clear();
    for (const auto& m : split_list(o.models)) {
        try {
            s.models.push_back(el::model_from_name(m));
        } catch (const std::invalid_argument&) {
            throw UsageError("--models: '" + m + "' is not one of vm, dp, mc, mn, barodesy");
        }
    }
    if (s.models.empty()) throw UsageError("--models '" + o.models + "': expected one or more of vm, dp, mc, mn, barodesy");
    rh::ViscosityParams& v = s.viscosity;
    v.friction.phi = o.phi_deg * rh::pi / 180.0;
    v.rho = o.rho;
    v.nu_min = o.nu_min;
    v.nu_max = o.nu_max;
    v.strain_rate_floor = o.strain_rate_floor;
    if (o.mn_calibration == "isochoric") v.mn_calibration = rh::MnCalibration::isochoric;
    else if (o.mn_calibration == "meridian") v.mn_calibration = rh::MnCalibration::meridian;
    else throw UsageError("--mn-calibration '" + o.mn_calibration + "': expected isochoric or meridian");
    if (o.friction == "constant") v.friction.law = rh::FrictionLaw::constant;
    else if (o.friction == "mu_i") v.friction.law = rh::FrictionLaw::mu_i;
    else if (o.friction == "mu_i_regularised") v.friction.law = rh::FrictionLaw::mu_i_regularised;
    else throw UsageError("--friction '" + o.friction + "': expected constant, mu_i or mu_i_regularised");
    v.friction.grain_diameter = o.grain_diameter;
    v.friction.rho_s = o.rho_s;
    v.friction.mu_s = o.mu_s;
    v.friction.mu_2 = o.mu_2;
    v.friction.i_0 = o.i_0;
    v.friction.mu_d = o.mu_d;
    v.friction.mu_inf = o.mu_inf;
    v.friction.alpha_reg = o.alpha_reg;
    v.friction.i_1n = o.i_1n;
    s.tau_y = o.tau_y;
    s.validate();
    return s;
}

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
              << "phi = " << fmt(r.phi * 180 / rh::pi) << " deg, p = " << fmt(r.p) << " Pa, rho = "
              << fmt(s.viscosity.rho) << " kg/m^3, nu cap [" << fmt(s.viscosity.nu_min) << ", "
              << fmt(s.viscosity.nu_max) << "] m^2/s\n\n";
    std::cout << "model            eta [Pa s] eta|D|/p |Tdev|/p  rel.DP  |T|/p eq.8 |Tdev-p/3 I|/p rel.DP  residual  nu [m^2/s] capped\n";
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
            std::cout << " (critical state, eqs. 17-19; not aligned with D by " << fmt(m.non_alignment * 180 / rh::pi, 4)
                      << " deg; in the MN yield function: residual " << fmt(m.mn_residual, 3) << ")";
        else if (std::isfinite(m.non_alignment) && m.model == el::Model::mn)
            std::cout << " (associated flow rule, eq. 20, would deviate from D by " << fmt(m.non_alignment * 180 / rh::pi, 4) << " deg)";
        std::cout << ":\n" << tensor_rows(m.t, "    ");
    }
    if (r.at_rest) std::cout << "\nAt rest: the stress is hydrostatic (inside every yield surface) and nu = nu_max.\n";
}

void print_table1_text(const std::vector<el::Report>& rows) {
    std::cout << "Table 1 of Rauter, Barker & Fellin (2020): element test, phi = "
              << fmt(rows.front().phi * 180 / rh::pi) << " deg, p = " << fmt(rows.front().p) << " Pa\n"
              << "Norm ||A|| = sqrt(tr(A^2)/2) (eq. 8). '|T|/p Table 1' is ||T_dev - (p/3) I||/p, which reproduces the\n"
              << "paper's ||T||/p column; '|T|/p eq.8' applies eq. 8 to T = T_dev - p I.\n\n"
              << "  D/|D| (x, y, z)          theta  model  eta|D|/p  |Tdev|/p  rel.  |T|/p Table 1  rel.  |T|/p eq.8  residual\n";
    for (const auto& r : rows) {
        bool first = true;
        for (const auto& m : r.results) {
            char lead[64];
            if (first)
                std::snprintf(lead, sizeof lead, "  %7.3f %7.3f %7.3f  %6.1f", r.tensor.d.xx / r.tensor.norm,
                              r.tensor.d.yy / r.tensor.norm, r.tensor.d.zz / r.tensor.norm, r.tensor.theta * 180 / rh::pi);
            else
                std::snprintf(lead, sizeof lead, "  %31s", "");
            char line[256];
            std::snprintf(line, sizeof line, "%s  %-5s %9.3f %9.3f %5.2f %14.3f %5.3f %11.3f %9.1e\n", lead,
                          el::name(m.model), m.eta_normd_over_p, m.tdev_norm_over_p, m.tdev_relative_to_dp,
                          m.t_paper_over_p, m.t_paper_relative_to_dp, m.t_norm_over_p, m.yield_residual);
            std::cout << line;
            first = false;
        }
    }
    std::cout << "\nNote: the paper prints ||T_dev||/p = 0.756 (1.27) for MN in triaxial compression; its own eta/||D|| = 0.380\n"
                 "and ||T||/p = 0.862 in the same row both follow from 0.760, the value on the MN yield surface (residual above).\n";
}

void run_element(const ElementOptions& o) {
    const int modes = (o.tensor.empty() ? 0 : 1) + (o.table1 ? 1 : 0) + (o.lode_sweep > 0 ? 1 : 0);
    if (modes == 0 && o.svg.empty())
        throw UsageError("element: expected one of --tensor, --table1, --lode-sweep N (or --svg FILE)");
    if (modes > 1) throw UsageError("element: --tensor, --table1 and --lode-sweep are exclusive: give one");
    if (o.lode_sweep < 0 || o.lode_sweep == 1 || o.lode_sweep > 1000000)
        throw UsageError("--lode-sweep " + std::to_string(o.lode_sweep) + ": expected a number of angles from 2 to 1000000");
    const el::Setup setup = make_setup(o);
    double l[3][3] = {};
    if (!o.tensor.empty()) parse_tensor(o.tensor, l);
    if (!o.svg.empty()) io::check_output_target(o.svg, o.force);

    json doc;
    std::vector<el::Report> reports;
    if (!o.tensor.empty()) {
        reports.push_back(el::evaluate(l, setup));
        for (const auto& w : reports.back().warnings) warn(w);
        doc = report_json(reports.back());
        if (!o.json) print_report_text(reports.back(), setup);
    } else if (o.table1) {
        json rows = json::array();
        for (const auto& d : el::table1_tensors()) {
            reports.push_back(el::evaluate(d, setup));
            rows.push_back(report_json(reports.back()));
        }
        doc["rows"] = rows;
        if (!o.json) print_table1_text(reports);
    } else if (o.lode_sweep > 0) {
        const auto sweep = el::lode_sweep(o.lode_sweep, setup);
        json pts = json::array();
        for (const auto& pt : sweep) {
            json j = {{"theta_deg", pt.theta * 180 / rh::pi}};
            for (std::size_t k = 0; k < setup.models.size(); ++k) j[el::name(setup.models[k])] = number_or_null(pt.radius[k]);
            pts.push_back(j);
        }
        doc = {{"phi_deg", o.phi_deg}, {"quantity", "||T_dev||/p at the Lode angle of D (aligned models)"}, {"lode_sweep", pts}};
        if (!o.json) {
            std::cout << "Deviatoric radius ||T_dev||/p (||A|| = sqrt(tr(A^2)/2)) against the Lode angle, phi = " << fmt(o.phi_deg) << " deg\n";
            std::cout << "  theta [deg]";
            for (auto m : setup.models) {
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
    if (!o.svg.empty()) {
        io::write_file_atomic(o.svg, deviatoric_plane_svg(setup, reports));
        if (!o.json) std::cout << "\nWrote " << o.svg << " (Fig. 3: the yield surfaces in the deviatoric plane)\n";
    }
    if (o.json) print_json(doc);
}

}  // namespace

void setup_element(CLI::App& app) {
    auto opt = std::make_shared<ElementOptions>();
    CLI::App* sub = app.add_subcommand(
        "element",
        "Element test (paper section 3): viscosity and stress of each yield surface for a strain-rate tensor.");
    sub->add_option("--tensor", opt->tensor,
                    "strain rate D [1/s]: \"Dxx Dyy Dzz Dxy Dxz Dyz\" or 9 components row-major (spaces or commas); "
                    "a trace or a skew part is removed with a warning");
    sub->add_flag("--table1", opt->table1, "reproduce the paper's Table 1 (three tensors, DP/MC/MN)");
    sub->add_option("--lode-sweep", opt->lode_sweep, "||T_dev||/p of each surface at N Lode angles from -30 to 30 deg (Fig. 3 data)");
    sub->add_option("--svg", opt->svg, "draw the surfaces in the deviatoric plane (Fig. 3) into this SVG file");
    sub->add_flag("--json", opt->json, "print one JSON document on stdout instead of text");
    sub->add_flag("--force", opt->force, "overwrite an existing --svg file");
    sub->add_option("--phi", opt->phi_deg, "friction angle phi [deg], (0, 90)")->capture_default_str();
    sub->add_option("--p", opt->p, "pressure p [Pa], >= 0")->capture_default_str();
    sub->add_option("--rho", opt->rho, "density rho [kg/m^3] for nu = eta/rho")->capture_default_str();
    sub->add_option("--models", opt->models, "any of vm, dp, mc, mn, barodesy (comma separated)")->capture_default_str();
    sub->add_option("--mn-calibration", opt->mn_calibration,
                    "k_MN: isochoric (eq. 34, MN = DP at theta = 0) or meridian (MN = MC at theta = +-30 deg)")
        ->capture_default_str();
    sub->add_option("--friction", opt->friction, "friction law: constant (mu = sin phi), mu_i (Jop et al. 2006), mu_i_regularised (Barker & Gray 2017)")
        ->capture_default_str();
    sub->add_option("--grain-diameter", opt->grain_diameter, "grain diameter d [m] (mu(I) laws)")->capture_default_str();
    sub->add_option("--rho-s", opt->rho_s, "grain density rho_s [kg/m^3] in I = 2||D|| d / sqrt(p/rho_s)")->capture_default_str();
    sub->add_option("--mu-s", opt->mu_s, "mu_s of mu(I)")->capture_default_str();
    sub->add_option("--mu-2", opt->mu_2, "mu_2 of mu(I)")->capture_default_str();
    sub->add_option("--i0", opt->i_0, "I_0 of mu(I)")->capture_default_str();
    sub->add_option("--mu-d", opt->mu_d, "mu_d of the regularised mu(I)")->capture_default_str();
    sub->add_option("--mu-inf", opt->mu_inf, "mu_inf of the regularised mu(I)")->capture_default_str();
    sub->add_option("--alpha-reg", opt->alpha_reg, "alpha of the regularised mu(I)")->capture_default_str();
    sub->add_option("--i1n", opt->i_1n, "I_1^N of the regularised mu(I) (required for it)")->capture_default_str();
    sub->add_option("--nu-min", opt->nu_min, "lower viscosity cap nu_min [m^2/s]")->capture_default_str();
    sub->add_option("--nu-max", opt->nu_max, "upper viscosity cap nu_max [m^2/s]")->capture_default_str();
    sub->add_option("--tau-y", opt->tau_y, "von Mises yield stress [Pa]; default sin(phi) p (agrees with DP)");
    sub->add_option("--strain-rate-floor", opt->strain_rate_floor, "||D|| [1/s] at or below which the material is at rest")
        ->capture_default_str();
    sub->footer(
        "Examples:\n"
        "  granvisc element --table1\n"
        "  granvisc element --tensor \"-2 1 1 0 0 0\" --models dp,mc,mn,barodesy\n"
        "  granvisc element --tensor \"0 0 0 0 0.5 0\" --p 1000 --json      (simple shear du/dz = 1 1/s)\n"
        "  granvisc element --tensor \"-1.155,0.577,0.577,0,0,0\"            (rounded input: trace removed, warned)\n"
        "  granvisc element --lode-sweep 61 --svg fig3.svg\n"
        "Sign convention: strain rate positive in extension, stress positive in tension, p positive in\n"
        "compression; Lode angle -30 deg in triaxial compression (one negative, two positive rates).");
    sub->callback([opt] { run_element(*opt); });
}

}  // namespace granvisc::app
