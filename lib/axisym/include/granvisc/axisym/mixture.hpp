// granvisc axisym: the mixture rule of the two phases (paper eqs. 36, 37).
//
//   rho = alpha rho_s + (1 - alpha) rho_a,    eta = alpha eta_s + (1 - alpha) eta_a,
// alpha the sand volume fraction. The one place the rule is written: densities on faces, the
// momentum-control-volume masses and the mass fluxes of the transport, and the viscosities of
// cells and corners all call it.
#pragma once

namespace granvisc::axisym {

/// The mixture rule (paper eqs. 36, 37) for amounts: a volume (or a volume flux) `total`, of
/// which `sand_part` is sand, carries sand_part * sand + (total - sand_part) * air of a quantity
/// whose value per unit volume is `sand` in the sand and `air` in the air (density, viscosity).
constexpr double mixture_of(double sand_part, double total, double sand, double air) {
    return sand_part * sand + (total - sand_part) * air;
}

/// The mixture rule (eqs. 36, 37) at sand volume fraction alpha: alpha sand + (1 - alpha) air.
constexpr double mixture(double alpha, double sand, double air) { return mixture_of(alpha, 1.0, sand, air); }

}  // namespace granvisc::axisym
