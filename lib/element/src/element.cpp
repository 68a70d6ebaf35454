#include "granvisc/element/element.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace granvisc::element {

using namespace granvisc::rheology;

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string num(double v) {
    std::ostringstream s;
    s.precision(6);
    s << v;
    return s.str();
}

/// Angle between the deviator of the associated flow direction and D, sign of lambda chosen so
/// that the angle is at most 90 deg (dissipative flow).
double flow_rule_angle(const Sym3& n, const Sym3& d) {
    const double a = deviatoric_angle(n, d);
    return a > pi / 2 ? pi - a : a;
}
}  // namespace

Surface Model::surface() const {
    if (barodesy_) throw std::invalid_argument("barodesy is not a yield surface: a stress law, not a viscosity");
    return surface_;
}

std::vector<std::string> model_names() { return rheology::surface_names(false, {barodesy_name}); }

Model model_from_name(const std::string& s) {
    if (s == barodesy_name) return Model::barodesy();
    for (const SurfaceInfo& e : surface_registry)
        if (s == e.name) return e.surface;
    throw std::invalid_argument(rheology::unknown_name_message(surface_kind, s, model_names()));
}

const char* name(Model m) { return m.is_barodesy() ? barodesy_name : rheology::short_name(m.surface()); }

const char* long_name(Model m) { return m.is_barodesy() ? barodesy_long_name : rheology::long_name(m.surface()); }

std::vector<Model> default_models() {
    std::vector<Model> out;
    for (const SurfaceInfo& e : surface_registry)
        if (e.granular) out.push_back(e.surface);
    return out;
}

void Setup::validate() const {
    if (!(std::isfinite(p) && p >= 0))
        throw std::invalid_argument("p = " + num(p) + " Pa: expected a finite pressure >= 0");
    if (models.empty())
        throw std::invalid_argument("models: expected at least one of " + rheology::join_names(model_names()));
    rheology::ViscosityParams v = viscosity;
    v.surface = Surface::drucker_prager;  // tau_y is checked below
    rheology::validate(v);
    if (!std::isfinite(tau_y))
        throw std::invalid_argument("tau_y = " + num(tau_y) + " Pa: expected a finite yield stress");
}

std::vector<Sym3> table1_tensors() {
    const double s = 1.0 / sqrt3;
    return {Sym3::diagonal(-2 * s, s, s), Sym3::diagonal(-1, 0, 1), Sym3::diagonal(2 * s, -s, -s)};
}

Report evaluate(const double l[3][3], const Setup& setup) {
    Report rep;
    const Sym3 sym{
        l[0][0], l[1][1], l[2][2], 0.5 * (l[0][1] + l[1][0]), 0.5 * (l[0][2] + l[2][0]), 0.5 * (l[1][2] + l[2][1])};
    const Sym3 skew_as_sym{0, 0, 0, 0.5 * (l[0][1] - l[1][0]), 0.5 * (l[0][2] - l[2][0]), 0.5 * (l[1][2] - l[2][1])};
    // ||W|| (eq. 8) of the skew part W: tr(W^2) = -2 (w01^2 + w02^2 + w12^2), so ||W||^2 = sum w^2.
    const double skew =
        std::sqrt(skew_as_sym.xy * skew_as_sym.xy + skew_as_sym.xz * skew_as_sym.xz + skew_as_sym.yz * skew_as_sym.yz);
    rep = evaluate(sym, setup);
    rep.tensor.skew_norm = skew;
    if (skew > 0) {
        rep.warnings.insert(rep.warnings.begin(),
                            "the tensor is not symmetric: its symmetric part is used (skew part of norm " + num(skew) +
                                " 1/s removed)");
    }
    return rep;
}

Report evaluate(const std::vector<double>& v, const Setup& setup) {
    if (v.size() != 6 && v.size() != 9)
        throw std::invalid_argument("tensor: " + std::to_string(v.size()) +
                                    " numbers: expected 6 (Dxx Dyy Dzz Dxy Dxz Dyz) or 9 (row-major)");
    double l[3][3];
    if (v.size() == 6) {
        const double m[3][3] = {{v[0], v[3], v[4]}, {v[3], v[1], v[5]}, {v[4], v[5], v[2]}};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) l[i][j] = m[i][j];
    } else {
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) l[i][j] = v[static_cast<std::size_t>(3 * i + j)];
    }
    return evaluate(l, setup);
}

Report evaluate(const Sym3& d_in, const Setup& setup) {
    setup.validate();
    if (!all_finite(d_in)) throw std::invalid_argument("strain rate: expected finite components");
    Report rep;
    rep.p = setup.p;
    rep.phi = setup.viscosity.friction.phi;
    const double tr = trace(d_in);
    const Sym3 d = deviator(d_in);
    TensorInfo& ti = rep.tensor;
    ti.d = d;
    ti.trace_removed = tr;
    if (tr != 0.0)
        rep.warnings.push_back("the tensor has trace " + num(tr) +
                               " 1/s: projected onto its deviator (incompressible flow, tr D = 0)");
    const DeviatoricInvariants inv = deviatoric_invariants(d);
    ti.norm = inv.norm;
    ti.i1 = trace(d);
    {  // scaled, so that they overflow to +-inf (reported, see below) instead of inf - inf = NaN
        const double sc = max_abs(d);
        const Sym3 u = sc > 0 ? (1.0 / sc) * d : d;
        ti.i2 = sc > 0 ? invariant2(u) * sc * sc : 0.0;
        ti.i3 = sc > 0 ? invariant3(u) * sc * sc * sc : 0.0;
    }
    ti.theta = inv.theta;
    ti.type = deformation_type(inv);
    rep.at_rest = inv.at_rest || inv.norm <= setup.viscosity.strain_rate_floor;
    if (rep.at_rest)
        rep.warnings.push_back("||D|| = " + num(inv.norm) + " 1/s is at or below the strain-rate floor " +
                               num(setup.viscosity.strain_rate_floor) +
                               " 1/s: at rest, nu = nu_max and the stress is hydrostatic");

    const double p = setup.p;
    const double mu_dp = [&] {
        ViscosityParams v = setup.viscosity;
        v.surface = Surface::drucker_prager;
        return yield_viscosity(v, d, p).radius;
    }();
    const double t_paper_dp = std::sqrt(mu_dp * mu_dp + 1.0 / 6.0);

    for (Model m : setup.models) {
        ModelResult r;
        r.model = m;
        r.non_alignment = nan;
        if (m.is_barodesy()) {
            const double mu = sin(setup.viscosity.friction.phi);
            const double k = matsuoka_nakai_k(mu, setup.viscosity.mn_calibration);
            r.mu = mu;
            r.t = barodesy_stress(d, p, k);
            r.eta = nan;
            r.eta_normd_over_p = nan;
            r.nu = nan;
            r.yield_residual = nan;
            r.mn_residual = p > 0 && !rep.at_rest
                                ? yield_residual(Surface::matsuoka_nakai, r.t, mu, 0.0, setup.viscosity.mn_calibration)
                                : nan;
            r.non_alignment = rep.at_rest ? nan : deviatoric_angle(r.t, d);
        } else {
            ViscosityParams v = setup.viscosity;
            v.surface = m.surface();
            v.tau_y = setup.tau_y >= 0 ? setup.tau_y : std::sin(v.friction.phi) * p;
            if (m.is(Surface::von_mises) && !(v.tau_y > 0))
                throw std::invalid_argument("tau_y = " + num(v.tau_y) +
                                            " Pa: von Mises needs a yield stress > 0 (p > 0 or --tau-y)");
            const YieldViscosity yv = yield_viscosity(v, d, p);
            r.mu = yv.mu;
            r.eta = yv.eta;
            r.eta_normd_over_p = rep.at_rest || !(p > 0) ? nan : yv.eta * inv.norm / p;
            r.t = aligned_stress(yv.eta, d, p);
            r.nu = capped_kinematic_viscosity(v, yv.eta);
            r.nu_clipped = !(yv.eta / v.rho >= v.nu_min && yv.eta / v.rho <= v.nu_max);
            r.yield_residual = p > 0 ? yield_residual(v.surface, r.t, m.is(Surface::von_mises) ? 0.0 : yv.mu, v.tau_y,
                                                      v.mn_calibration)
                                     : nan;
            if (!rep.at_rest && p > 0) {
                if (m.is(Surface::matsuoka_nakai)) r.non_alignment = flow_rule_angle(matsuoka_nakai_normal(r.t), d);
                if (m.is(Surface::drucker_prager))
                    r.non_alignment = flow_rule_angle(drucker_prager_normal(r.t, yv.mu), d);
            }
        }
        const Sym3 tdev = deviator(r.t);
        const double tdev_norm = scaled_norm(tdev);
        if (p > 0) {
            r.tdev_norm_over_p = tdev_norm / p;
            r.tdev_relative_to_dp = r.tdev_norm_over_p / mu_dp;
            r.t_norm_over_p = scaled_norm(r.t) / p;
            r.t_paper_over_p = scaled_norm(tdev - (p / 3.0) * Sym3::identity()) / p;
            r.t_paper_relative_to_dp = r.t_paper_over_p / t_paper_dp;
        } else {
            r.tdev_norm_over_p = r.tdev_relative_to_dp = r.t_norm_over_p = r.t_paper_over_p = r.t_paper_relative_to_dp =
                nan;
        }
        rep.results.push_back(r);
    }
    warn_non_finite(rep, setup);
    return rep;
}

void warn_non_finite(Report& rep, const Setup& setup) {
    const TensorInfo& t = rep.tensor;
    const std::string scale = "||D|| = " + num(t.norm) + " 1/s, p = " + num(setup.p) + " Pa";
    if (!std::isfinite(t.i2) || !std::isfinite(t.i3))
        rep.warnings.push_back(
            std::string(!std::isfinite(t.i2) ? "I2" : "I3") + " of D exceeds the double range (" + scale +
            "): reported as null; the Lode angle and the results are computed on the rescaled tensor");
    if (rep.at_rest || !(setup.p > 0)) return;  // undefined there by definition (and said so)
    for (const auto& r : rep.results) {
        std::vector<std::string> bad;
        auto check = [&](const char* name, double v) {
            if (!std::isfinite(v)) bad.emplace_back(name);
        };
        if (!r.model.is_barodesy()) {
            check("eta", r.eta);
            check("yield_residual", r.yield_residual);
            check("nu", r.nu);
        }
        check("mu", r.mu);
        check("tdev_norm_over_p", r.tdev_norm_over_p);
        check("t_norm_over_p", r.t_norm_over_p);
        if (bad.empty() && !r.model.is_barodesy() && std::fabs(r.yield_residual) > 1e-8) {
            rep.warnings.push_back(std::string(name(r.model)) + ": the stress misses its own yield surface (residual " +
                                   num(r.yield_residual) + "): its numbers under- or overflow the double range at " +
                                   scale + "; the result is meaningless at these magnitudes");
            continue;
        }
        if (bad.empty()) continue;
        std::string names;
        for (const auto& b : bad) names += (names.empty() ? "" : ", ") + b;
        rep.warnings.push_back(std::string(name(r.model)) + ": " + names + " not finite (reported as null): mu = " +
                               num(r.mu) + " and the stress overflow the double range at " + scale +
                               "; the result is meaningless at these magnitudes");
    }
}

std::vector<SweepPoint> lode_sweep(int n, const Setup& setup) {
    if (n < 2 || n > 1000000)
        throw std::invalid_argument("lode sweep N = " + std::to_string(n) + ": expected 2 ... 1000000");
    std::vector<SweepPoint> out;
    Setup s = setup;
    if (!(s.p > 0)) s.p = 1.0;
    for (int i = 0; i < n; ++i) {
        SweepPoint pt;
        pt.theta = -pi / 6 + (pi / 3) * i / (n - 1);
        const Report r = evaluate(unit_strain_rate(pt.theta), s);
        for (const auto& m : r.results) pt.radius.push_back(m.tdev_norm_over_p);
        out.push_back(pt);
    }
    return out;
}

}  // namespace granvisc::element
