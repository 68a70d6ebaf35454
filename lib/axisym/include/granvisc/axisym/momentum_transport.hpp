// granvisc axisym: momentum transported with the mass fluxes of the VOF sweeps (conservative form).
//
// The advective form rho^{n+1} (v . grad) v (advection.hpp) lets a face that held air and fills
// with sand keep the air's velocity. Here the momentum rho v of every staggered control volume
// (CV) is moved by the same mass fluxes that move alpha, in the same direction-split sweeps
// (Rudman 1997; Arrufat et al. 2021 for staggered grids):
//   cell mass flux per face  m_f = rho_a Q_f + (rho_s - rho_a) F_f   (Q: volume, F: sand volume),
//   CV mass flux             the mean of the two half cells' fluxes (a u-CV is the right half of
//                            cell i-1 and the left half of cell i; a w-CV the top half of cell j-1
//                            and the bottom half of cell j; on the open top the half cell below),
//   one sweep                M' = M - sum_f m_f + D,      (M v)' = M v - sum_f m_f v_f + D v,
// D = the CV's share of Weymouth & Yue's dilation term rho(alpha_c) sum_f Q_f of its cells. Then
// M' is exactly the mean of the two half cells' masses after the sweep, i.e. the density of the
// CV that the momentum equation uses, and v' = (M v)' / M' leaves a uniform v unchanged. v_f is
// the face value of the TVD scheme (advection.hpp: van Leer, Sweby's form) or upwind. With one
// density (D = sum_f m_f, M' = M) this is the advective update of advection.hpp, sweep by sweep;
// where the density varies v' can leave the range of v over the sweep's three-CV stencil (a CV of
// air that sand enters and leaves within one sub-step), so v' is limited to that range, and
// counted (StepReport::transport_limited).
#pragma once

#include <string>
#include <vector>

#include "granvisc/axisym/advection.hpp"
#include "granvisc/axisym/grid.hpp"
#include "granvisc/axisym/vof.hpp"
#include "granvisc/rheology/names.hpp"

namespace granvisc::axisym {

/// How the momentum is advected: advective form (advection.hpp) or moved with the mass fluxes (here).
enum class MomentumTransportForm { advective, conservative };
/// Its names (rheology/names.hpp): advective, conservative.
const rheology::NameTable<MomentumTransportForm>& name_table(MomentumTransportForm);

class MomentumTransport {
public:
    /// Start a step: the CV masses from alpha^n, the velocities u^n, w^n.
    void begin(const Grid& g, const std::vector<double>& alpha, const std::vector<double>& u,
               const std::vector<double>& w, double rho_sand, double rho_air, AdvectionScheme scheme);
    /// One VOF sweep (the observer of advect_volume_fraction).
    void sweep(const SweepFluxes& s);
    /// The transported velocities at the end of the VOF sub-steps [m/s].
    const std::vector<double>& u() const { return u_; }
    const std::vector<double>& w() const { return w_; }
    /// The CV masses (per radian, divided by h^3: a cell holds rho r_i / h) of the u- and w-faces.
    const std::vector<double>& mass_u() const { return mu_; }
    const std::vector<double>& mass_w() const { return mw_; }
    /// CV values limited to their stencil's range since begin().
    long limited() const { return limited_; }

private:
    /// One CV: v' = (M v - out_mom + D v) / M' with M' = M - out_mass + D (m becomes M'), limited
    /// to [lo, hi] (counted).
    double advance(double& m, double v, double out_mass, double out_mom, double dil, double lo, double hi);
    void sweep_u(const SweepFluxes& s);
    void sweep_w(const SweepFluxes& s);
    const Grid* g_ = nullptr;
    double rho_s_ = 0, rho_a_ = 0;
    bool tvd_ = true;
    std::vector<double> u_, w_, mu_, mw_;        // velocities and CV masses (per radian / h^3)
    std::vector<double> mf_, dil_, face_, tmp_;  // scratch: cell-face mass fluxes, dilation, CV-face fluxes
    long limited_ = 0;
};

}  // namespace granvisc::axisym
