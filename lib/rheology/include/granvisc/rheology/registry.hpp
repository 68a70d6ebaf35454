// granvisc rheology kernel: the registry of yield surfaces and friction laws.
//
// One table per kind (yield surfaces, friction laws, MN calibrations), read by every consumer: the command line and the
// scenes (names, and the list of known names in their help and errors), the element test, both solvers, the OpenFOAM
// case writer and the plug-in (its run-time class names). An unknown name is refused with the
// list of known ones, in the same words everywhere (unknown_name_message).
// Adding a yield surface: lib/rheology/README.md, "Adding a yield surface".
#ifndef GRANVISC_RHEOLOGY_REGISTRY_HPP
#define GRANVISC_RHEOLOGY_REGISTRY_HPP

#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include "friction.hpp"
#include "names.hpp"
#include "yield_surface.hpp"

namespace granvisc {
namespace rheology {

/// A registered yield surface.
struct SurfaceInfo {
    Surface surface;
    const char* name;            ///< short name: command line, JSON, OpenFOAM dictionaries
    const char* long_name;       ///< for reports and figures
    bool needs_lode_angle;       ///< whether y depends on theta: depends_on_lode_angle (yield_surface.hpp)
    bool granular;               ///< pressure-dependent (mu p): usable by shallow, collapse, OpenFOAM
    const char* parameters;      ///< the parameters it reads besides the friction law's
    const char* openfoam_model;  ///< the plug-in's viscosityModel name; "" when it has none
};

/// Every yield surface granvisc evaluates, in the order reports list them.
constexpr SurfaceInfo surface_registry[] = {
    {Surface::von_mises, "vm", "von Mises", depends_on_lode_angle(Surface::von_mises), false, "tau_y", ""},
    {Surface::drucker_prager, "dp", "Drucker-Prager", depends_on_lode_angle(Surface::drucker_prager), true, "",
     "granularDruckerPrager"},
    {Surface::mohr_coulomb, "mc", "Mohr-Coulomb", depends_on_lode_angle(Surface::mohr_coulomb), true, "",
     "granularMohrCoulomb"},
    {Surface::matsuoka_nakai, "mn", "Matsuoka-Nakai", depends_on_lode_angle(Surface::matsuoka_nakai), true,
     "mn_calibration", "granularMatsuokaNakai"},
};

/// A registered friction law.
struct FrictionLawInfo {
    FrictionLaw law;
    const char* name;           ///< command line, JSON, OpenFOAM dictionaries
    const char* long_name;      ///< for reports and help texts
    const char* parameters;     ///< the FrictionParams fields it reads
    const char* openfoam_name;  ///< the plug-in's "friction" keyword value
};

constexpr FrictionLawInfo friction_law_registry[] = {
    {FrictionLaw::constant, "constant", "mu = sin(phi)", "phi", "constant"},
    {FrictionLaw::mu_i, "mu_i", "mu(I) (Jop et al. 2006)", "mu_s, mu_2, i_0, grain_diameter, rho_s", "muI"},
    {FrictionLaw::mu_i_regularised, "mu_i_regularised", "regularised mu(I) (Barker & Gray 2017)",
     "mu_s, mu_d, mu_inf, alpha_reg, i_1n, i_0, grain_diameter, rho_s", "muIRegularised"},
};

/// A registered calibration of the Matsuoka-Nakai surface (k_MN, yield_surface.hpp).
struct MnCalibrationInfo {
    MnCalibration calibration;
    const char* name;  ///< command line, JSON, OpenFOAM dictionaries ("calibration" keyword)
};

constexpr MnCalibrationInfo mn_calibration_registry[] = {
    {MnCalibration::isochoric, "isochoric"},
    {MnCalibration::meridian, "meridian"},
};

/// The registry entry of a surface (every enumerator is registered, the tests check; one that is
/// not is a programming error, thrown as std::logic_error).
inline const SurfaceInfo& info(Surface s) {
    for (const SurfaceInfo& e : surface_registry)
        if (e.surface == s) return e;
    throw std::logic_error("yield surface " + std::to_string(static_cast<int>(s)) + " is not in surface_registry");
}
inline const FrictionLawInfo& info(FrictionLaw f) {
    for (const FrictionLawInfo& e : friction_law_registry)
        if (e.law == f) return e;
    throw std::logic_error("friction law " + std::to_string(static_cast<int>(f)) + " is not in friction_law_registry");
}

/// Short name (command line, JSON, OpenFOAM dictionaries) and long name of a surface.
inline const char* short_name(Surface s) { return info(s).name; }
inline const char* long_name(Surface s) { return info(s).long_name; }
/// The name of a friction law.
inline const char* to_string(FrictionLaw f) { return info(f).name; }

/// The short names of the registered surfaces (granular_only: those usable by the solvers and
/// OpenFOAM), in registry order.
inline std::vector<std::string> surface_names(bool granular_only = false) {
    std::vector<std::string> out;
    for (const SurfaceInfo& e : surface_registry)
        if (e.granular || !granular_only) out.push_back(e.name);
    return out;
}
/// The same followed by names a consumer adds (such as "auto" or "barodesy").
inline std::vector<std::string> surface_names(bool granular_only, std::initializer_list<const char*> extra) {
    std::vector<std::string> out = surface_names(granular_only);
    for (const char* e : extra) out.push_back(e);
    return out;
}
/// The short names of the surfaces the OpenFOAM plug-in offers.
inline std::vector<std::string> openfoam_surface_names() {
    std::vector<std::string> out;
    for (const SurfaceInfo& e : surface_registry)
        if (e.openfoam_model[0] != '\0') out.push_back(e.name);
    return out;
}
inline std::vector<std::string> friction_law_names() {
    std::vector<std::string> out;
    for (const FrictionLawInfo& e : friction_law_registry) out.push_back(e.name);
    return out;
}

/// The names of the MN calibrations, the default (isochoric) first.
inline std::vector<std::string> mn_calibration_names() {
    std::vector<std::string> out;
    for (const MnCalibrationInfo& e : mn_calibration_registry) out.push_back(e.name);
    return out;
}
/// The name of an MN calibration.
inline const char* to_string(MnCalibration c) {
    for (const MnCalibrationInfo& e : mn_calibration_registry)
        if (e.calibration == c) return e.name;
    return "";
}

/// The friction laws' and MN calibrations' names as name tables (names.hpp), from their registries.
inline const NameTable<FrictionLaw>& name_table(FrictionLaw) {
    static const NameTable<FrictionLaw> t = [] {
        NameTable<FrictionLaw> n{"friction law", {}};
        for (const FrictionLawInfo& e : friction_law_registry) n.entries.emplace_back(e.law, e.name);
        return n;
    }();
    return t;
}
inline const NameTable<MnCalibration>& name_table(MnCalibration) {
    static const NameTable<MnCalibration> t = [] {
        NameTable<MnCalibration> n{"MN calibration", {}};
        for (const MnCalibrationInfo& e : mn_calibration_registry) n.entries.emplace_back(e.calibration, e.name);
        return n;
    }();
    return t;
}

/// What each registry's names are called in messages ("unknown yield surface 'xx' ...").
constexpr const char* surface_kind = "yield surface";
constexpr const char* friction_law_kind = "friction law";
constexpr const char* mn_calibration_kind = "MN calibration";

/// The surface of a short name; throws std::invalid_argument naming the known ones.
/// granular_only: only the pressure-dependent surfaces count (solvers, OpenFOAM).
inline Surface surface_from_name(const std::string& name, bool granular_only = false) {
    for (const SurfaceInfo& e : surface_registry)
        if (name == e.name && (e.granular || !granular_only)) return e.surface;
    throw std::invalid_argument(unknown_name_message(surface_kind, name, surface_names(granular_only)));
}

/// The friction law of a name; throws std::invalid_argument naming the known ones.
inline FrictionLaw friction_law_from_name(const std::string& name) {
    for (const FrictionLawInfo& e : friction_law_registry)
        if (name == e.name) return e.law;
    throw std::invalid_argument(unknown_name_message(friction_law_kind, name, friction_law_names()));
}

/// The MN calibration of a name; throws std::invalid_argument naming the known ones.
inline MnCalibration mn_calibration_from_name(const std::string& name) {
    for (const MnCalibrationInfo& e : mn_calibration_registry)
        if (name == e.name) return e.calibration;
    throw std::invalid_argument(unknown_name_message(mn_calibration_kind, name, mn_calibration_names()));
}

}  // namespace rheology
}  // namespace granvisc

#endif
