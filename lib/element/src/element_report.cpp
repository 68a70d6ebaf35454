#include "granvisc/element/element_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "granvisc/io/number.hpp"
#include "granvisc/scene/scene.hpp"

namespace granvisc::element {

namespace rh = granvisc::rheology;
using nlohmann::json;

namespace {

std::string fmt(double x, int digits = 6) { return io::significant(x, digits); }

/// The three rows of a tensor, each "[ a b c ]" after `indent`.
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

/// v with `digits` significant digits right-aligned in `width` columns, "-" where not finite.
std::string cell(double v, int width, int digits = 4) {
    std::string s = std::isfinite(v) ? fmt(v, digits) : "-";
    if (static_cast<int>(s.size()) < width) s = std::string(static_cast<std::size_t>(width) - s.size(), ' ') + s;
    return s;
}

}  // namespace

json sym_json(const rh::Sym3& a) {
    json rows = json::array();
    for (int i = 0; i < 3; ++i) {
        json row = json::array();
        for (int j = 0; j < 3; ++j) row.push_back(rh::component(a, i, j));
        rows.push_back(row);
    }
    return rows;
}

io::Record report_json(const Report& r, const std::optional<io::Record>& choice) {
    const TensorInfo& t = r.tensor;
    io::Record doc;
    doc.put("tensor", io::Record()
                          .put("D", sym_json(t.d), "1/s")
                          .put("norm", t.norm, "1/s")
                          .put("I1", t.i1, "1/s")
                          .put("I2", t.i2, "1/s^2")
                          .put("I3", t.i3, "1/s^3")
                          .put("lode_angle_deg", t.theta * 180.0 / rh::pi, "deg")
                          .put("deformation", rh::to_string(t.type))
                          .put("trace_removed", t.trace_removed, "1/s")
                          .put("skew_norm_removed", t.skew_norm, "1/s"));
    doc.put("phi_deg", r.phi * 180.0 / rh::pi, "deg").put("p", r.p, "Pa").put("at_rest", r.at_rest);
    doc.put("norm", "||A|| = sqrt(tr(A^2)/2) (eq. 8)");
    std::vector<io::Record> results;
    for (const auto& m : r.results) {
        io::Record j;
        j.put("model", name(m.model)).put("eta", m.eta, "Pa s").put("eta_normD_over_p", m.eta_normd_over_p, "1");
        j.put("tdev_norm_over_p", m.tdev_norm_over_p, "1").put("tdev_relative_to_dp", m.tdev_relative_to_dp, "1");
        j.put("t_norm_over_p", m.t_norm_over_p, "1").put("t_table1_over_p", m.t_paper_over_p, "1");
        j.put("t_table1_relative_to_dp", m.t_paper_relative_to_dp, "1").put("T", sym_json(m.t), "Pa");
        j.put("yield_residual", m.yield_residual, "1").put("nu", m.nu, "m^2/s").put("nu_clipped", m.nu_clipped);
        j.put("mu", m.mu, "1");
        if (m.model.is_barodesy()) {
            j.put("mn_yield_residual", m.mn_residual, "1");
            j.put("non_alignment_deg", m.non_alignment * 180.0 / rh::pi, "deg");
        } else if (std::isfinite(m.non_alignment)) {
            j.put("flow_rule_angle_deg", m.non_alignment * 180.0 / rh::pi, "deg");
        }
        results.push_back(j);
    }
    doc.put("results", results);
    if (choice) doc.put("auto", *choice);
    return doc;
}

std::string report_text(const Report& r, const Setup& s, const std::optional<io::Record>& choice) {
    const TensorInfo& t = r.tensor;
    std::ostringstream o;
    o << "Strain rate D [1/s] used (symmetric, deviatoric):\n" << tensor_rows(t.d, "  ");
    o << "  ||D|| = " << fmt(t.norm) << " 1/s  (||A|| = sqrt(tr(A^2)/2), eq. 8)\n"
      << "  I1 = " << fmt(t.i1) << "  I2 = " << fmt(t.i2) << "  I3 = " << fmt(t.i3) << "\n"
      << "  Lode angle = " << fmt(t.theta * 180 / rh::pi, 8) << " deg: " << rh::to_string(t.type) << "\n"
      << "phi = " << fmt(r.phi * 180 / rh::pi) << " deg, p = " << fmt(r.p) << " Pa, rho = " << fmt(s.viscosity.rho)
      << " kg/m^3, nu cap [" << fmt(s.viscosity.nu_min) << ", " << fmt(s.viscosity.nu_max) << "] m^2/s\n\n";
    o << "model            eta [Pa s] eta|D|/p |Tdev|/p  rel.DP  |T|/p eq.8 |Tdev-p/3 I|/p rel.DP  residual  "
         "nu [m^2/s] capped\n";
    for (const auto& m : r.results) {
        std::string nm = long_name(m.model);
        nm.resize(16, ' ');
        o << nm << cell(m.eta, 10) << cell(m.eta_normd_over_p, 9) << cell(m.tdev_norm_over_p, 9)
          << cell(m.tdev_relative_to_dp, 8) << cell(m.t_norm_over_p, 11) << cell(m.t_paper_over_p, 14)
          << cell(m.t_paper_relative_to_dp, 7) << cell(m.yield_residual, 10, 2) << cell(m.nu, 11)
          << (m.model.is_barodesy() ? "      -" : (m.nu_clipped ? "    yes" : "     no")) << "\n";
    }
    o << "\nStress T = 2 eta D - p I [Pa] (tension positive):\n";
    for (const auto& m : r.results) {
        o << "  " << long_name(m.model);
        if (m.model.is_barodesy())
            o << " (critical state, eqs. 17-19; not aligned with D by " << fmt(m.non_alignment * 180 / rh::pi, 4)
              << " deg; in the MN yield function: residual " << fmt(m.mn_residual, 3) << ")";
        else if (std::isfinite(m.non_alignment) && m.model.is(rh::Surface::matsuoka_nakai))
            o << " (associated flow rule, eq. 20, would deviate from D by " << fmt(m.non_alignment * 180 / rh::pi, 4)
              << " deg)";
        o << ":\n" << tensor_rows(m.t, "    ");
    }
    if (r.at_rest) o << "\nAt rest: the stress is hydrostatic (inside every yield surface) and nu = nu_max.\n";
    if (choice)
        o << "\nauto: " << (*choice)["chosen"].get<std::string>() << ": " << (*choice)["reason"].get<std::string>()
          << "\n";
    return o.str();
}

std::string table1_text(const std::vector<Report>& rows) {
    std::ostringstream o;
    o << "Table 1 of Rauter, Barker & Fellin (2020): element test, phi = " << fmt(rows.front().phi * 180 / rh::pi)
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
                          name(m.model), m.eta_normd_over_p, m.tdev_norm_over_p, m.tdev_relative_to_dp,
                          m.t_paper_over_p, m.t_paper_relative_to_dp, m.t_norm_over_p, m.yield_residual);
            o << line;
            first = false;
        }
    }
    o << "\nNote: the paper prints ||T_dev||/p = 0.756 (1.27) for MN in triaxial compression; its own "
         "eta/||D|| = 0.380\n"
         "and ||T||/p = 0.862 in the same row both follow from 0.760, the value on the MN yield surface "
         "(residual above).\n";
    return o.str();
}

io::Record lode_sweep_json(const std::vector<SweepPoint>& sweep, const Setup& s) {
    std::vector<io::Record> pts;
    for (const auto& pt : sweep) {
        io::Record j;
        j.put("theta_deg", pt.theta * 180 / rh::pi, "deg");
        for (std::size_t k = 0; k < s.models.size(); ++k) j.put(name(s.models[k]), pt.radius[k], "1");
        pts.push_back(j);
    }
    io::Record d;
    d.put("phi_deg", s.viscosity.friction.phi * 180 / rh::pi, "deg");
    d.put("quantity", "||T_dev||/p at the Lode angle of D (aligned models)").put("lode_sweep", pts);
    return d;
}

std::string lode_sweep_text(const std::vector<SweepPoint>& sweep, const Setup& s) {
    std::ostringstream o;
    o << "Deviatoric radius ||T_dev||/p (||A|| = sqrt(tr(A^2)/2)) against the Lode angle, phi = "
      << fmt(s.viscosity.friction.phi * 180 / rh::pi) << " deg\n";
    o << "  theta [deg]";
    for (auto m : s.models) {
        std::string nm = name(m);
        o << "  " << std::string(nm.size() < 10 ? 10 - nm.size() : 0, ' ') << nm;
    }
    o << "\n";
    for (const auto& pt : sweep) {
        o << cell(pt.theta * 180 / rh::pi, 13, 6);
        for (double y : pt.radius) o << "  " << cell(y, 10, 6);
        o << "\n";
    }
    return o.str();
}

io::Record effects_json(const Request& rq, const json& sc) {
    io::Record e;
    e.put("models", scene::at(sc, "effects.yield_surface"));
    e.put("friction_law", rh::to_string(rq.setup.viscosity.friction.law));
    e.put("mn_calibration", scene::at(sc, "effects.mn_calibration"));
    e.put("viscosity_cap", json{rq.setup.viscosity.nu_min, rq.setup.viscosity.nu_max}, "m^2/s");
    if (rq.setup.viscosity.friction.law == rh::FrictionLaw::mu_i_regularised)
        e.put("i_1n", rq.setup.viscosity.friction.i_1n, "1");  // given, or the lower root of C(I)
    return e;
}

}  // namespace granvisc::element
