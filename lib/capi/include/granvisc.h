/* granvisc C interface: the viscosity of many strain-rate tensors, the element test and the two
 * solvers (granvisc_run), for other languages (ctypes, cffi, Fortran's bind(C), Julia's ccall) -
 * libgranvisc_c.so.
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
#define GRANVISC_C_ABI 4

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

/** What granvisc_run gives (opaque): a status, a message, the document, named arrays and the
 *  warnings, owned by the library until granvisc_result_free. */
typedef struct granvisc_result granvisc_result;

/** granvisc_run's progress: `fraction` [0, 1] of the whole study done, `time` [s] the simulated
 *  time of the current collapse run (0 for the shallow solver), `user` as given to granvisc_run.
 *  Called before every time step of a collapse (the auto pilot's included) and of a 1D shallow
 *  run, and after every IDA step of a quasi-2D shallow sweep (from the calling thread, while the
 *  sweep's workers run; at least every 50 ms); a nonzero return asks the study to stop cleanly:
 *  the current run ends after its step with the state it reached (GRANVISC_STOPPED; a stopped
 *  quasi-2D sweep gives no document, a stopped 1D study that of its completed runs). It must
 *  not throw or longjmp. */
typedef int (*granvisc_progress)(double fraction, double time, void* user);

/** granvisc_result_status: completed; a failed computation (the command line's exit code 1: a
 *  blow-up, a budget spent, a failed IDA solve), the document holding what was computed when
 *  there is one; refused input (exit code 2), no document; stopped by the progress callback,
 *  the document of the state reached (none when auto's pilot was stopped). */
#define GRANVISC_COMPLETED 0
#define GRANVISC_FAILED 1
#define GRANVISC_REFUSED 2
#define GRANVISC_STOPPED 3

/** Run `command` on a scene, as the command line runs it: "collapse" is `granvisc collapse --run
 *  --json` (with output.folder set, its folder written as --out writes it), "shallow" is
 *  `granvisc shallow --json`. The scene: the file `scene_file` (NULL: none), read as --scene
 *  reads it, and over it `scene_json` (NULL: none), the JSON text of a scene object whose keys
 *  replace the file's, section by section; keys left out take their defaults. Keys and values
 *  are checked by the scene library (lib/scene) against the command's schema, and refused in
 *  the command line's words. A collapse refuses what --run does not do: geometry.sweep_aspect,
 *  output.openfoam and the OpenFOAM settings. `progress` may be NULL.
 *  The result's document is the JSON document `--json` prints (units, version, resolved scene);
 *  its arrays, each with a name, a unit and a shape (C order):
 *    collapse  "r" (n_r) and "z" (n_z) [m], the cell centres; per model M ("dp", "mc", ...), at
 *              each state handed over (the write times, then "interrupted" or "last_good" when
 *              the run ended so): "M/time" (n_t) [s], "M/h" (n_t, n_r) [m] the deposit profile,
 *              and on the grid (n_t, n_z, n_r): "M/alpha" [1], "M/u", "M/w" [m/s] (radial,
 *              vertical, cell-centred), "M/p" [Pa], "M/normD" [1/s] (||D|| = sqrt(tr(D^2)/2),
 *              eq. 8), "M/theta_deg" [deg] (Lode angle, 0 at rest), "M/eta" [Pa s];
 *    shallow   mode 1d: per model "M/z" (n_z) [m], "M/u" and "M/u_exact" (n_z) [m/s] (Bagnold;
 *              NaN when none); mode quasi2d, over the document's runs and their stations:
 *              "eps" (n_run) [1], "x" and "depth" (n_run, n_station) [m], "sigma" (n_face) [1]
 *              (z / h of the faces), and (n_run, n_station, n_face) "z" [m], "u" [m/s] (from
 *              the solver's cell centres, solver1d/README.md), "theta_deg" [deg], "normD"
 *              [1/s], "tau_xx", "tau_yy", "tau_zz", "tau_xz" [Pa] (2 rho nu D), "p" [Pa].
 *  Returns NULL only when out of memory; never throws. */
GRANVISC_C_API granvisc_result* granvisc_run(const char* command, const char* scene_file, const char* scene_json,
                                             granvisc_progress progress, void* user);

/** Go on with the collapse run whose output folder is `folder`, stopped (by the progress
 *  callback, a signal, numerics.max_steps or max_wall_s) or killed: what `granvisc collapse
 *  --resume folder` does. The run's scene comes from its restart state (folder/restart, or the
 *  staging folder a killed run left); `scene_json` (NULL: none) may set only the run-control keys
 *  numerics.max_steps, max_wall_s, checkpoint_every_s and threads, any other key is refused.
 *  The study ends in `folder` as it would have never interrupted: its finished models kept, the
 *  one in progress resumed from its state, the others run; the result as granvisc_run's for
 *  "collapse" (the arrays hold the states of this call's runs: the resumed model's from where it
 *  went on). Refused: no run in `folder`, a finished run, a state of another format version or
 *  damaged, an aspect sweep's folder (resumed by the command line only). A state written by
 *  another build gives a warning. Returns NULL only when out of memory; never throws. */
GRANVISC_C_API granvisc_result* granvisc_resume(const char* folder, const char* scene_json, granvisc_progress progress,
                                                void* user);

/** GRANVISC_COMPLETED, GRANVISC_FAILED, GRANVISC_REFUSED or GRANVISC_STOPPED. */
GRANVISC_C_API int granvisc_result_status(const granvisc_result* r);
/** Why the run failed or was refused, one line in the command line's words ("" otherwise). */
GRANVISC_C_API const char* granvisc_result_message(const granvisc_result* r);
/** The JSON document ("" when there is none). */
GRANVISC_C_API const char* granvisc_result_document(const granvisc_result* r);
/** The run's warnings, one per line ("" when none). */
GRANVISC_C_API const char* granvisc_result_warnings(const granvisc_result* r);
/** The number of arrays; array i's name, unit, dimensions (`*ndim`, `*shape`: ndim sizes) and
 *  values (C order), valid until granvisc_result_free; NULL for i out of range. */
GRANVISC_C_API size_t granvisc_result_arrays(const granvisc_result* r);
GRANVISC_C_API const char* granvisc_result_array_name(const granvisc_result* r, size_t i);
GRANVISC_C_API const char* granvisc_result_array_unit(const granvisc_result* r, size_t i);
GRANVISC_C_API const double* granvisc_result_array(const granvisc_result* r, size_t i, size_t* ndim,
                                                   const size_t** shape);
/** Free a result (NULL: nothing). */
GRANVISC_C_API void granvisc_result_free(granvisc_result* r);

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
