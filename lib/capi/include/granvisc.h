/* granvisc C interface: the rheology kernel's batch evaluation for other languages (ctypes,
 * cffi, Fortran's bind(C), Julia's ccall) - libgranvisc_c.so.
 *
 * One call evaluates n strain-rate tensors D [1/s] (6 doubles each: xx yy zz xy xz yz, the
 * trace is removed) at pressures p [Pa] for one yield surface, and writes what the element
 * test (`granvisc element --tensor`) reports for each:
 *   eta     [Pa s]   viscosity on the yield surface, uncapped (+inf at rest)
 *   nu      [m^2/s]  clamp(eta / rho, nu_min, nu_max)
 *   radius  [-]      ||T_dev|| / p (NaN for p = 0), ||A|| = sqrt(tr(A^2)/2) (paper eq. 8)
 *   ratio   [-]      ||T_dev|| relative to Drucker-Prager
 *   theta   [rad]    Lode angle of dev(D) (eq. 12)
 * Any output pointer may be NULL. Angles in the parameters are in degrees (_deg). */
#ifndef GRANVISC_H
#define GRANVISC_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(GRANVISC_C_BUILD) && defined(__GNUC__)
#define GRANVISC_C_API __attribute__((visibility("default")))
#else
#define GRANVISC_C_API
#endif

/** The version of this interface; granvisc_params.abi must hold it. */
#define GRANVISC_C_ABI 1

/** The parameters of one evaluation; granvisc_default_params fills in granvisc's defaults. */
typedef struct granvisc_params {
    int abi;                   /**< GRANVISC_C_ABI */
    const char* surface;       /**< a name of granvisc_surface_names(): "vm", "dp", "mc", "mn" */
    double phi_deg;            /**< friction angle [deg], mu = sin(phi); default 36.5 */
    double rho;                /**< bulk density [kg/m^3] for nu = eta / rho; default 1430 */
    double nu_min, nu_max;     /**< the cap [m^2/s]; default 1e-5, 1 */
    double tau_y;              /**< von Mises yield stress [Pa]; < 0: sin(phi) p per tensor */
    double strain_rate_floor;  /**< ||D|| [1/s] at or below which at rest; default 0 */
    double p_min;              /**< pressure floor [Pa]; default 0 */
    const char* mn_calibration; /**< "isochoric" (eq. 34, default) or "meridian" */
} granvisc_params;

/** granvisc's defaults (Rauter, Barker & Fellin 2020: phi = 36.5 deg, surface "mn"). */
GRANVISC_C_API void granvisc_default_params(granvisc_params* prm);

/** Evaluate n tensors d[6 i .. 6 i + 5] at pressures p[i * p_stride] (p_stride 0: p[0] for all).
 *  Returns 0, or 2 for invalid parameters (then granvisc_last_error says which). */
GRANVISC_C_API int granvisc_evaluate(const granvisc_params* prm, size_t n, const double* d, const double* p, size_t p_stride,
                      double* eta, double* nu, double* radius, double* ratio, double* theta);

/** The message of the last failed call in this thread ("" when none). */
GRANVISC_C_API const char* granvisc_last_error(void);

/** The names `surface` takes (the registry's, lib/rheology registry.hpp), in registry order,
 *  separated by ", ": "vm, dp, mc, mn". An unknown name makes granvisc_evaluate return 2 with
 *  "unknown yield surface 'xx' (known: vm, dp, mc, mn)". */
GRANVISC_C_API const char* granvisc_surface_names(void);

/** The granvisc version, e.g. "0.1.0". */
GRANVISC_C_API const char* granvisc_version(void);

#ifdef __cplusplus
}
#endif

#endif
