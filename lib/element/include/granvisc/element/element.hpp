// granvisc element test (paper section 3): the viscosity and stress that each yield surface
// gives for one strain-rate tensor, with the checks that make a result trustworthy.
//
// Input: a 3x3 strain-rate tensor [1/s] as given by a user. It is projected onto what the
// rheology is defined for, and each projection is reported as a warning (data, not printing):
//   - a non-symmetric tensor is replaced by its symmetric part D = (L + L^T)/2 (eq. 4);
//   - a trace is removed (incompressible flow, eq. 2): rounded input such as the paper's
//     (-1.155, 0.577, 0.577) has tr = -0.001, and eq. 12 applied to it naively gives -29.2 deg
//     instead of -30 deg.
// Per model (von Mises, Drucker-Prager, Mohr-Coulomb, Matsuoka-Nakai, and Barodesy for the
// non-aligned comparison), with T = 2 eta D - p I and the norm ||A|| = sqrt(tr(A^2)/2) (eq. 8):
//   eta [Pa s], eta ||D|| / p, ||T_dev|| / p and its ratio to DP,
//   ||T|| / p by eq. 8 (t_norm_over_p) and ||T_dev - (p/3) I|| / p (t_paper_over_p: the
//   quantity that reproduces Table 1's ||T||/p column), the stress tensor, the relative yield
//   residual, nu = eta / rho after the cap and whether the cap acted.
#pragma once

#include <string>
#include <vector>

#include "granvisc/rheology/rheology.hpp"

namespace granvisc::element {

/// A model of the element test: a registered yield surface (rheology/registry.hpp), or
/// Barodesy, which is element-only: a stress law of its own (eqs. 17-19), not a viscosity, so
/// the solvers, the batch and OpenFOAM cannot take it and the surface registry does not hold it.
class Model {
public:
    /// Every registered yield surface is a model.
    constexpr Model(rheology::Surface s) : surface_(s) {}  // NOLINT(google-explicit-constructor)
    static constexpr Model barodesy() { return Model(); }
    constexpr bool is_barodesy() const { return barodesy_; }
    /// Whether this is the yield surface s.
    constexpr bool is(rheology::Surface s) const { return !barodesy_ && surface_ == s; }
    /// The yield surface; throws std::invalid_argument for Barodesy, which is none.
    rheology::Surface surface() const;
    friend constexpr bool operator==(const Model& a, const Model& b) {
        return a.barodesy_ == b.barodesy_ && (a.barodesy_ || a.surface_ == b.surface_);
    }

private:
    constexpr Model() : barodesy_(true) {}
    rheology::Surface surface_ = rheology::Surface::drucker_prager;  ///< unused for Barodesy
    bool barodesy_ = false;
};

/// Barodesy's name and long name, the element-only model.
constexpr const char* barodesy_name = "barodesy";
constexpr const char* barodesy_long_name = "Barodesy";

/// The names the element test takes: the registry's surfaces, then barodesy.
std::vector<std::string> model_names();
/// The model of a name of model_names(); throws std::invalid_argument in the registry's words
/// (unknown yield surface 'xx' (known: vm, dp, mc, mn, barodesy)).
Model model_from_name(const std::string& name);
const char* name(Model m);
const char* long_name(Model m);
/// The default models: the registry's pressure-dependent (granular) surfaces, dp, mc, mn.
std::vector<Model> default_models();

/// What the element test is evaluated with. Angles in rad.
struct Setup {
    double p = 1.0;                                ///< pressure p [Pa]; >= 0
    std::vector<Model> models = default_models();  ///< non-empty
    rheology::ViscosityParams viscosity;           ///< phi (friction.phi), rho, cap, MN calibration, friction law
    double tau_y = -1.0;                           ///< von Mises yield stress [Pa]; < 0: sin(phi) p (agrees with DP)
    void validate() const;
};

/// The tensor after projection, with its invariants (of the deviatoric D actually used).
struct TensorInfo {
    rheology::Sym3 d;               ///< D used [1/s]: symmetric, traceless
    double norm = 0;                ///< ||D|| (eq. 8) [1/s]
    double i1 = 0, i2 = 0, i3 = 0;  ///< invariants of D (eqs. 5, 7, 11)
    double theta = 0;               ///< Lode angle [rad] (eq. 12, paper's sign convention)
    rheology::DeformationType type = rheology::DeformationType::at_rest;
    double trace_removed = 0;  ///< tr of the symmetric input [1/s]
    double skew_norm = 0;      ///< ||(L - L^T)/2|| (eq. 8 norm) of the input [1/s]
};

struct ModelResult {
    Model model = rheology::Surface::drucker_prager;
    double eta = 0;                  ///< [Pa s] on the yield surface (uncapped); +inf at rest; NaN for Barodesy
    double eta_normd_over_p = 0;     ///< eta ||D|| / p; NaN at rest and for Barodesy
    double tdev_norm_over_p = 0;     ///< ||T_dev|| / p
    double tdev_relative_to_dp = 0;  ///< ||T_dev|| / ||T_dev,DP||
    double t_norm_over_p = 0;        ///< ||T|| / p with eq. 8 applied to T = T_dev - p I
    double t_paper_over_p = 0;       ///< ||T_dev - (p/3) I|| / p: Table 1's "||T||/p" column
    double t_paper_relative_to_dp = 0;
    rheology::Sym3 t;           ///< stress [Pa], tension positive
    double yield_residual = 0;  ///< relative residual of the model's own yield function; NaN for Barodesy
    double mn_residual = 0;     ///< Barodesy only: its stress in the Matsuoka-Nakai yield function
    double nu = 0;              ///< eta / rho after the cap [m^2/s] (Barodesy: NaN)
    bool nu_clipped = false;    ///< the cap acted
    double mu = 0;              ///< friction coefficient used (sin(phi) or mu(I))
    double non_alignment = 0;   ///< [rad] Barodesy: angle between T_dev and D; MN/DP: between
                                ///< the associated flow direction dev(df/dT) and D; NaN otherwise
};

struct Report {
    TensorInfo tensor;
    double p = 0;
    double phi = 0;
    bool at_rest = false;
    std::vector<ModelResult> results;
    std::vector<std::string> warnings;  ///< the projections applied, in words
};

/// Evaluate a (possibly non-symmetric, compressible) tensor L[i][j] [1/s].
Report evaluate(const double l[3][3], const Setup& setup);
Report evaluate(const rheology::Sym3& d, const Setup& setup);
/// Evaluate a tensor [1/s] of 6 components (Dxx Dyy Dzz Dxy Dxz Dyz: symmetric) or 9 (row-major);
/// throws std::invalid_argument for any other count.
Report evaluate(const std::vector<double>& components, const Setup& setup);

/// Append a warning for every quantity of `rep` that should be finite but is not (an invariant of
/// a huge tensor, a result whose numbers overflow): no null is reported without saying why.
/// Called by evaluate().
void warn_non_finite(Report& rep, const Setup& setup);

/// Table 1's three strain-rate tensors, exact: (-2, 1, 1)/sqrt3, (-1, 0, 1), (2, -1, -1)/sqrt3.
std::vector<rheology::Sym3> table1_tensors();

/// Deviatoric radius ||T_dev|| / p of each surface at Lode angle theta (Fig. 3's data).
struct SweepPoint {
    double theta = 0;            ///< [rad]
    std::vector<double> radius;  ///< per model of Setup::models (Barodesy: ||T_dev||/p of its stress)
};
std::vector<SweepPoint> lode_sweep(int n, const Setup& setup);

}  // namespace granvisc::element
