/* granvisc C interface: the viscosity of many strain-rate tensors and the element test, for other
 * languages (ctypes, cffi, Fortran's bind(C), Julia's ccall) - libgranvisc_c.so.
 *
 * Parameters are the scene keys of `granvisc element` (its --scene-keys): "material.phi_deg",
 * "material.mu_s", "effects.friction", ... set on a granvisc_params by name; a key left out takes
 * its default, which is the kernel's (rheology::ViscosityParams, declared once in
 * rheology/material.hpp). granvisc_keys() lists them with type, unit, default and range. Every
 * value is checked as the command line checks it, and refused in its words.
 *
 * granvisc_evaluate evaluates n tensors D [1/s] (6 doubles each: xx yy zz xy xz yz; a trace is
 * removed) at pressures p [Pa] for one yield surface, as `granvisc element --batch` does, and
 * writes per tensor (any output pointer may be NULL):
 *   eta     [Pa s]   viscosity on the yield surface, uncapped (+inf at rest)
 *   nu      [m^2/s]  clamp(eta / rho, nu_min, nu_max)
 *   radius  [-]      ||T_dev|| / p (NaN for p = 0), ||A|| = sqrt(tr(A^2)/2) (paper eq. 8)
 *   ratio   [-]      ||T_dev|| relative to Drucker-Prager
 *   theta   [rad]    Lode angle of dev(D) (eq. 12)
 * A tensor that cannot be evaluated (a non-finite component, its own p not finite and >= 0, von
 * Mises without tau_y at p = 0) gets NaN in every output, and granvisc_warnings() says so, once
 * per kind of problem (the rule of --batch, lib/element/README.md); with GRANVISC_STRICT the call
 * refuses it instead. A bad parameter, surface or common pressure is refused (return 2).
 *
 * granvisc_element returns the element test's records (`granvisc element --tensor --json`) of n
 * tensors as JSON text.
 *
 * Errors: a call returns 0 (or non-NULL), or 2 (NULL) with granvisc_last_error() saying what was
 * refused, in the command line's words. Strings returned stay valid until the next call of the
 * same function in the same thread. */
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

/** The version of this interface; granvisc_abi() returns the library's. */
#define GRANVISC_C_ABI 2

/** GRANVISC_C_ABI of the loaded library (a caller checks it against its own). */
GRANVISC_C_API int granvisc_abi(void);

/** A set of parameters: scene keys and their values (opaque). */
typedef struct granvisc_params granvisc_params;

/** A new, empty set (every key at its default); free it with granvisc_params_free. */
GRANVISC_C_API granvisc_params* granvisc_params_new(void);
GRANVISC_C_API void granvisc_params_free(granvisc_params* prm);

/** Set the number key `key` ("material.phi_deg") to `value` in the key's unit (degrees for
 *  _deg keys). Checked when used. Returns 0, or 2 for a NULL argument. */
GRANVISC_C_API int granvisc_params_set(granvisc_params* prm, const char* key, double value);

/** Set `key` from text as its command-line flag reads it: a name ("effects.friction" = "mu_i"),
 *  a list of names separated by commas ("effects.yield_surface" = "dp,mc,auto"), a number. */
GRANVISC_C_API int granvisc_params_set_text(granvisc_params* prm, const char* key, const char* text);

/** The keys a call takes, as a JSON array of {"key", "name", "type", "unit", "default", "min",
 *  "max", "min_open", "max_open", "choices", "flag", "help"} (an infinite bound is null):
 *  "viscosity" (granvisc_evaluate: material.* and effects.friction, effects.mn_calibration) or
 *  "element" (granvisc_element: also effects.yield_surface, effects.auto_tolerance). NULL for
 *  another name. */
GRANVISC_C_API const char* granvisc_keys(const char* call);

/** The yield surface granvisc_evaluate takes when `surface` is NULL: the kernel's default ("dp"). */
GRANVISC_C_API const char* granvisc_default_surface(void);

/** granvisc_evaluate's flag: the first tensor that cannot be evaluated is refused (return 2; the
 *  outputs are then left partly written), not NaN. */
#define GRANVISC_STRICT 1u

/** Evaluate n tensors d[6 i .. 6 i + 5] at pressures p[i * p_stride] (p_stride 0: p[0] for all,
 *  checked as the command line's --p) on the yield surface `surface` (a name of
 *  granvisc_surface_names(); NULL: granvisc_default_surface()). prm may be NULL (defaults).
 *  Returns 0 (then granvisc_warnings() holds the warnings, "" when none) or 2. */
GRANVISC_C_API int granvisc_evaluate(const granvisc_params* prm, const char* surface, unsigned flags, size_t n,
                                     const double* d, const double* p, size_t p_stride, double* eta, double* nu,
                                     double* radius, double* ratio, double* theta);

/** The element test of n tensors, each `components` doubles of d (6: Dxx Dyy Dzz Dxy Dxz Dyz;
 *  9: row-major, its symmetric part used and the skew part reported), at pressures
 *  p[i * p_stride]: a JSON array of n records, each what `granvisc element --tensor ... --json`
 *  prints (tensor, phi_deg, p, at_rest, norm, results, auto when asked for, effects) without the
 *  provenance, units and scene the command line adds, plus "warnings" (that tensor's). The models
 *  are effects.yield_surface (default dp, mc, mn; "auto" allowed). NULL when a tensor or a
 *  parameter is refused. granvisc_warnings() holds the warnings, one per kind over the tensors. */
GRANVISC_C_API const char* granvisc_element(const granvisc_params* prm, size_t n, size_t components, const double* d,
                                            const double* p, size_t p_stride);

/** The warnings of the last granvisc_evaluate or granvisc_element in this thread, one per line
 *  ("" when none). */
GRANVISC_C_API const char* granvisc_warnings(void);

/** The message of the last failed call in this thread ("" when none). */
GRANVISC_C_API const char* granvisc_last_error(void);

/** The names `surface` takes (the registry's, lib/rheology registry.hpp), in registry order,
 *  separated by ", ": "vm, dp, mc, mn". An unknown name is refused as "unknown yield surface
 *  'xx' (known: vm, dp, mc, mn)". */
GRANVISC_C_API const char* granvisc_surface_names(void);

/** The granvisc version, e.g. "0.2.0". */
GRANVISC_C_API const char* granvisc_version(void);

#ifdef __cplusplus
}
#endif

#endif
