// The registry of yield surfaces, friction laws and MN calibrations (registry.hpp): every enumerator is registered
// once, names round-trip, an unknown name is refused with the list of known ones, and the
// consumers that take names (the element test, the OpenFOAM writer) accept every registered one.
#include <catch2/catch.hpp>

#include <set>
#include <stdexcept>
#include <string>

#include "granvisc/element/element.hpp"
#include "granvisc/rheology/params.hpp"
#include "granvisc/rheology/registry.hpp"

using namespace granvisc::rheology;

TEST_CASE("registry: each surface is registered once with a unique name, and names round-trip",
          "[rheology][registry]") {
    std::set<std::string> names;
    std::set<int> ids;
    for (const SurfaceInfo& e : surface_registry) {
        CHECK(names.insert(e.name).second);
        CHECK(ids.insert(static_cast<int>(e.surface)).second);
        CHECK(surface_from_name(e.name) == e.surface);
        CHECK(std::string(short_name(e.surface)) == e.name);
        CHECK(e.needs_lode_angle == depends_on_lode_angle(e.surface));
        CHECK(std::string(e.long_name).size() > 2);
        // a granular surface is one the OpenFOAM plug-in offers too
        CHECK(e.granular == (e.openfoam_model[0] != '\0'));
    }
    for (Surface s : {Surface::von_mises, Surface::drucker_prager, Surface::mohr_coulomb, Surface::matsuoka_nakai})
        CHECK(ids.count(static_cast<int>(s)) == 1);
    std::set<std::string> laws;
    for (const FrictionLawInfo& e : friction_law_registry) {
        CHECK(laws.insert(e.name).second);
        CHECK(friction_law_from_name(e.name) == e.law);
        CHECK(std::string(to_string(e.law)) == e.name);
    }
    CHECK(laws.size() == 3);
    std::set<int> calibrations;
    for (const MnCalibrationInfo& e : mn_calibration_registry) {
        CHECK(calibrations.insert(static_cast<int>(e.calibration)).second);
        CHECK(mn_calibration_from_name(e.name) == e.calibration);
        CHECK(std::string(to_string(e.calibration)) == e.name);
    }
    for (MnCalibration c : {MnCalibration::isochoric, MnCalibration::meridian})
        CHECK(calibrations.count(static_cast<int>(c)) == 1);
    CHECK(mn_calibration_names().front() == to_string(ViscosityParams{}.mn_calibration));  // the default first
}

TEST_CASE("registry: an unknown name is refused naming the known ones, in one wording", "[rheology][registry]") {
    CHECK_THROWS_WITH(surface_from_name("mcc"), "unknown yield surface 'mcc' (known: vm, dp, mc, mn)");
    CHECK_THROWS_WITH(surface_from_name("vm", true), "unknown yield surface 'vm' (known: dp, mc, mn)");
    CHECK_THROWS_WITH(friction_law_from_name("muI"),
                      "unknown friction law 'muI' (known: constant, mu_i, mu_i_regularised)");
    CHECK_THROWS_WITH(mn_calibration_from_name("Meridian"),
                      "unknown MN calibration 'Meridian' (known: isochoric, meridian)");
    CHECK_THROWS_WITH(granvisc::element::model_from_name("xx"),
                      "unknown yield surface 'xx' (known: vm, dp, mc, mn, barodesy)");
}

TEST_CASE("registry: the element test takes every registered surface by its name", "[rheology][registry]") {
    for (const SurfaceInfo& e : surface_registry)
        CHECK(std::string(granvisc::element::name(granvisc::element::model_from_name(e.name))) == e.name);
}
