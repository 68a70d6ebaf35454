// granvisc foam tests against the real OpenFOAM v1912: for each of the paper's cases (5 mm
// cells) the written case meshes (blockMesh; checkMesh "Mesh OK.", two geometric directions,
// equal front and back wedge angles), setFields places the sand volume of the geometry (to
// 0.5 %), and 10 time steps run with each of DP, MC and MN (and mu(I) with DP and MN, the regularised mu(I) with MN)
// with floating-point trapping on; after the last step, the nu OpenFOAM wrote equals granvisc's kernel evaluated on
// OpenFOAM's own U and p to 1e-10 relative.
//
// Which U and p: the mixture corrects nu before the momentum equation, from the U and p of the
// previous time step (nOuterCorrectors 1). So nu written at step 10 is compared with
// kinematic_viscosity(D, p) where p is the p written at step 9 and D = symm(grad U) with
// grad U computed by OpenFOAM's postProcess -func "grad(U)" from the U written at step 9 (the
// same Gauss linear gradient the plug-in takes). Fields are written with 17 digits (exact
// doubles). The plug-in's own record of what it used (writeInputs: D_<nu>, p_<nu>) is checked
// against the same D and p.
//
// The Courant time stepping (momentumPredictor no, no viscous limit) runs the low cylinder at
// 10 mm cells to its end: in Courant-sized steps, conserving the sand, and with the deposit of
// granvisc's own module at the same cell. A sand sheet sliding on the base follows the exact
// u = U0 - a t (Coulomb's friction of the sheet's and the air's weight, from the plug-in's wall-face
// viscosity).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <string>

#include "granvisc/collapse/run.hpp"
#include "granvisc/foam/case_writer.hpp"
#include "granvisc/foam/dictionaries.hpp"
#include "granvisc/foam/wedge.hpp"
#include "granvisc/rheology/viscosity.hpp"
#include "granvisc/rheology/well_posedness.hpp"
#include "../axisym/helpers.hpp"
#include "../sliding_sheet.hpp"
#include "openfoam_helpers.hpp"

using namespace granvisc;
namespace ft = granvisc::foam::test;
using ft::fs::path;

namespace {

constexpr double test_cell = 0.005;  // [m]: coarse, for CI time
constexpr double test_dt = 0.002;    // [s], fixed
constexpr int test_steps = 10;

rheology::Surface surface_of(const std::string& model) {
    if (model == "dp") return rheology::Surface::drucker_prager;
    if (model == "mc") return rheology::Surface::mohr_coulomb;
    return rheology::Surface::matsuoka_nakai;
}

collapse::CollapseCase test_case(const std::string& name, const std::string& model,
                                 rheology::FrictionLaw friction = rheology::FrictionLaw::constant) {
    collapse::CollapseCase c = collapse::preset(name);
    c.sand.surface = surface_of(model);
    c.sand.friction.law = friction;
    if (friction == rheology::FrictionLaw::mu_i) {
        // none of the kernel's defaults, so that a coefficient the plug-in failed to read (and
        // left at its default) shows as a mismatch with the kernel; and a strain-rate floor
        // (the plug-in's optional strainRateFloor) that puts some slow cells at rest
        rheology::FrictionParams& f = c.sand.friction;
        f.mu_s = 0.4;
        f.mu_2 = 0.65;
        f.i_0 = 0.3;
        f.grain_diameter = 7e-4;
        f.rho_s = 2650;
        c.sand.strain_rate_floor = 0.05;
    }
    if (friction == rheology::FrictionLaw::mu_i_regularised) {
        // Barker & Gray's law with none of the kernel's defaults (as for mu_i), I_1^N from C(I)
        rheology::FrictionParams& f = c.sand.friction;
        f.mu_s = 0.35;
        f.mu_d = 0.6;
        f.mu_inf = 0.04;
        f.i_0 = 0.08;
        f.alpha_reg = 1.8;
        f.i_1n = rheology::well_posed_i1n(f);
        f.grain_diameter = 6e-4;
        f.rho_s = 2600;
        c.sand.nu_max = 100;  // so that slow cells (I < I_1^N) are below the cap and really compared
    }
    c.numerics.cell = test_cell;
    return c;
}

/// Write the case, install the plug-in library built by the wmake test, mesh it, set the sand.
path prepare(const collapse::CollapseCase& c, const foam::OpenfoamOptions& o, const std::string& tag) {
    ft::fs::create_directories(ft::work_dir());
    const path dir = ft::work_dir() / tag;
    foam::write_case(c, o, dir, true);
    ft::fs::copy_file(ft::plugin_library_path(), dir / "plugin" / "lib" / "libgranularViscosity.so",
                      ft::fs::copy_options::overwrite_existing);
    REQUIRE(ft::run(dir, "blockMesh", "log.blockMesh") == 0);
    REQUIRE(ft::run(dir, "checkMesh", "log.checkMesh") == 0);
    REQUIRE(ft::run(dir, "setFields", "log.setFields") == 0);
    return dir;
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
    return n;
}

double wedge_angle_in_log(const std::string& log, const std::string& patch) {
    const std::string key = "Wedge " + patch + " with angle ";
    const std::size_t p = log.find(key);
    if (p == std::string::npos) return -1;
    return std::stod(log.substr(p + key.size()));
}

void check_mesh(const std::string& name) {
    ft::require_openfoam();
    const collapse::CollapseCase c = test_case(name, "dp");
    foam::OpenfoamOptions o;
    const path dir = prepare(c, o, "mesh-" + name);
    const std::string log = ft::read_text(dir / "log.checkMesh");
    INFO(log);
    CHECK(log.find("Mesh OK.") != std::string::npos);
    CHECK(log.find("Mesh has 2 geometric (non-empty/wedge) directions") != std::string::npos);
    const foam::WedgeMesh m = foam::wedge_mesh(c, o);
    CHECK(log.find("cells:            " + std::to_string(m.n_r * m.n_z)) != std::string::npos);

    // checkMesh's own report of the wedge angles (it does not flag unequal ones)
    const double half_deg = 0.5 * o.wedge_angle * 180.0 / M_PI;
    CHECK(wedge_angle_in_log(log, "front") == Approx(half_deg).epsilon(1e-6));
    CHECK(wedge_angle_in_log(log, "back") == Approx(half_deg).epsilon(1e-6));

    // and from the points: every off-axis point lies on the plane at +a/2 or -a/2
    const std::vector<double> pts = ft::read_list_file(dir / "constant" / "polyMesh" / "points", 3);
    std::size_t front = 0, back = 0, axis = 0;
    double worst = 0;
    for (std::size_t i = 0; i < pts.size(); i += 3) {
        const double x = pts[i], y = pts[i + 1];
        if (std::hypot(x, y) < 1e-12) {
            ++axis;
            continue;
        }
        (y < 0 ? front : back) += 1;
        worst = std::max(worst, std::fabs(std::atan2(std::fabs(y), x) - 0.5 * o.wedge_angle));
    }
    CHECK(front == back);
    CHECK(front == static_cast<std::size_t>(m.n_r * (m.n_z + 1)));
    CHECK(axis == static_cast<std::size_t>(m.n_z + 1));
    CHECK(worst < 1e-12);
}

void check_sand_volume(const std::string& name) {
    ft::require_openfoam();
    const collapse::CollapseCase c = test_case(name, "dp");
    foam::OpenfoamOptions o;
    const path dir = prepare(c, o, "sand-" + name);
    REQUIRE(ft::run(dir, "postProcess -func writeCellVolumes -time 0", "log.writeCellVolumes") == 0);
    const std::vector<double> v = ft::read_internal_field(dir / "0" / "V", 1);
    const std::vector<double> a = ft::read_internal_field(dir / "0" / "alpha.sand", 1, v.size());
    REQUIRE(a.size() == v.size());
    double sand = 0;
    std::size_t fractional = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        sand += a[i] * v[i];
        if (a[i] != 0.0 && a[i] != 1.0) ++fractional;
    }
    const double geometric = foam::sand_volume_in_wedge(c, o.wedge_angle);
    std::printf("%s: setFields sand volume %.10g m^3, geometric %.10g m^3, relative difference %.3g\n", name.c_str(),
                sand, geometric, sand / geometric - 1);
    CHECK(fractional == 0);  // cylinderToCell fills whole cells
    CHECK(std::fabs(sand / geometric - 1) < 5e-3);
}

struct NuComparison {
    std::size_t cells = 0, uncapped = 0, uncapped_sand = 0;
    double max_rel_error = 0, max_d_error = 0, max_p_error = 0, max_rel_vs_dp = 0;
    double mu_min = 1e300, mu_max = -1e300;  ///< friction coefficient the kernel used, uncapped sand cells
    double max_rel_vs_default = 0;           ///< against the kernel with the default mu(I) coefficients, uncapped
    std::size_t floored = 0;                 ///< cells at rest by the strain-rate floor (0 < ||D|| <= floor)
    std::size_t below_i1n = 0;  ///< uncapped sand cells on the regularised law's low-I branch (0 < I < I_1^N)
};

NuComparison compare_nu(const path& dir, const collapse::CollapseCase& c, const std::string& nu_name) {
    const std::vector<path> times = ft::time_dirs(dir);
    REQUIRE(times.size() == static_cast<std::size_t>(test_steps));
    const path last = times.back(), prev = times[times.size() - 2];
    REQUIRE(ft::run(dir, "postProcess -func 'grad(U)' -time " + prev.filename().string(), "log.gradU") == 0);

    const std::vector<double> nu = ft::read_internal_field(last / nu_name, 1);
    const std::size_t n = nu.size();
    const std::vector<double> p = ft::read_internal_field(prev / "p", 1, n);
    const std::vector<double> g = ft::read_internal_field(prev / "grad(U)", 9, n);
    const std::vector<double> d_used = ft::read_internal_field(last / ("D_" + nu_name), 6, n);
    const std::vector<double> p_used = ft::read_internal_field(last / ("p_" + nu_name), 1, n);
    const std::vector<double> alpha = ft::read_internal_field(prev / "alpha.sand", 1, n);
    REQUIRE(p.size() == n);
    REQUIRE(g.size() == 9 * n);

    // the kernel's parameters as the plug-in reads them: phi written in degrees
    rheology::ViscosityParams prm = c.sand;
    prm.friction.phi = (c.sand.friction.phi * 180.0 / M_PI) * M_PI / 180.0;
    rheology::ViscosityParams dp = prm;
    dp.surface = rheology::Surface::drucker_prager;
    rheology::ViscosityParams defaults = prm;
    defaults.friction = rheology::FrictionParams{};
    defaults.friction.law = prm.friction.law;
    defaults.friction.phi = prm.friction.phi;
    if (prm.friction.law ==
        rheology::FrictionLaw::mu_i_regularised)  // the defaults' own I_1^N, so both have a low-I branch
        defaults.friction.i_1n = rheology::well_posed_i1n(defaults.friction);
    defaults.strain_rate_floor = 0;
    const rheology::ViscosityModel model(prm);

    NuComparison out;
    out.cells = n;
    double d_scale = 0, p_scale = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double* t = &g[9 * i];  // xx xy xz yx yy yz zx zy zz
        const rheology::Sym3 d{t[0], t[4], t[8], 0.5 * (t[1] + t[3]), 0.5 * (t[2] + t[6]), 0.5 * (t[5] + t[7])};
        const double expected = rheology::kinematic_viscosity(prm, d, p[i]);
        const rheology::YieldViscosity y = model.yield_viscosity(d, p[i]);
        if (y.at_rest && y.inv.norm > 0) ++out.floored;
        out.max_rel_error = std::max(out.max_rel_error, std::fabs(nu[i] - expected) / expected);
        const bool uncapped = expected > prm.nu_min * (1 + 1e-9) && expected < prm.nu_max * (1 - 1e-9);
        if (uncapped) {
            ++out.uncapped;
            if (alpha[i] > 0.5) {
                ++out.uncapped_sand;
                out.mu_min = std::min(out.mu_min, y.mu);
                out.mu_max = std::max(out.mu_max, y.mu);
                if (y.inertial_number > 0 && y.inertial_number < prm.friction.i_1n) ++out.below_i1n;
                const double nu_default = rheology::kinematic_viscosity(defaults, d, p[i]);
                out.max_rel_vs_default =
                    std::max(out.max_rel_vs_default, std::fabs(expected - nu_default) / nu_default);
            }
            const double nu_dp = rheology::kinematic_viscosity(dp, d, p[i]);
            out.max_rel_vs_dp = std::max(out.max_rel_vs_dp, std::fabs(expected - nu_dp) / nu_dp);
        }
        const double* u = &d_used[6 * i];  // xx xy xz yy yz zz
        const double du[6] = {u[0] - d.xx, u[1] - d.xy, u[2] - d.xz, u[3] - d.yy, u[4] - d.yz, u[5] - d.zz};
        for (double e : du) out.max_d_error = std::max(out.max_d_error, std::fabs(e));
        d_scale = std::max(d_scale, rheology::max_abs(d));
        out.max_p_error = std::max(out.max_p_error, std::fabs(p_used[i] - p[i]));
        p_scale = std::max(p_scale, std::fabs(p[i]));
    }
    out.max_d_error /= d_scale;
    out.max_p_error /= p_scale;
    return out;
}

void check_run(const std::string& name, const std::string& model, foam::Solver solver,
               rheology::FrictionLaw friction = rheology::FrictionLaw::constant) {
    ft::require_openfoam();
    const collapse::CollapseCase c = test_case(name, model, friction);
    foam::OpenfoamOptions o;
    o.solver = solver;
    o.write_precision = 17;
    o.write_inputs = true;
    const std::string solver_name = rheology::name_of(solver);
    const path dir =
        prepare(c, o, "run-" + name + "-" + model + "-" + rheology::to_string(friction) + "-" + solver_name);

    // 10 fixed steps, every one written
    const std::string set = "foamDictionary system/controlDict -entry ";
    REQUIRE(ft::run(dir,
                    set + "adjustTimeStep -set no && " + set + "deltaT -set " + std::to_string(test_dt) + " && " + set +
                        "endTime -set " + std::to_string(test_steps * test_dt) + " && " + set +
                        "writeControl -set timeStep && " + set + "writeInterval -set 1",
                    "log.foamDictionary") == 0);
    const int rc = ft::run(dir, solver_name, "log." + solver_name);
    const std::string log = ft::read_text(dir / ("log." + solver_name));
    INFO(log.substr(log.size() > 4000 ? log.size() - 4000 : 0));
    REQUIRE(rc == 0);
    CHECK(log.find("trapFpe: Floating point exception trapping enabled") != std::string::npos);
    CHECK(log.find("Selecting incompressible transport model " + foam::plugin_model_name(c.sand.surface)) !=
          std::string::npos);
    CHECK(count(log, "\nTime = ") == static_cast<std::size_t>(test_steps));
    CHECK(log.find("\nEnd") != std::string::npos);

    const std::string nu_name = solver == foam::Solver::inter_foam ? "nu1" : "nu.sand";
    const NuComparison r = compare_nu(dir, c, nu_name);
    std::printf(
        "%s %s %s: %zu cells, %zu uncapped (%zu in sand); max |nu - kernel|/kernel = %.3g; D used vs symm(grad U) "
        "%.3g; p used vs p %.3g; max |nu - nu_DP|/nu_DP (uncapped) = %.3g; mu in [%.4g, %.4g]; vs default coefficients "
        "%.3g; %zu cells at rest by the strain-rate floor\n",
        name.c_str(), model.c_str(), solver_name.c_str(), r.cells, r.uncapped, r.uncapped_sand, r.max_rel_error,
        r.max_d_error, r.max_p_error, r.max_rel_vs_dp, r.mu_min, r.mu_max, r.max_rel_vs_default, r.floored);
    CHECK(r.max_rel_error <= 1e-10);
    CHECK(r.max_d_error <= 1e-12);
    CHECK(r.max_p_error == 0.0);
    CHECK(r.uncapped_sand >= 20);  // the comparison is not only of capped values, and covers sand
    if (c.sand.surface == rheology::Surface::drucker_prager) CHECK(r.max_rel_vs_dp == 0.0);
    else CHECK(r.max_rel_vs_dp > 1e-3);  // the Lode angle matters: the surface is really MC/MN
    if (friction != rheology::FrictionLaw::constant) {
        CHECK(r.mu_max - r.mu_min > 0.05);   // mu(I) really depends on the inertial number
        CHECK(r.max_rel_vs_default > 1e-2);  // the case's coefficients, not the defaults, were used
    }
    if (friction == rheology::FrictionLaw::mu_i_regularised) {
        std::printf("  %zu uncapped sand cells on the low-I branch (I < I_1^N = %.6g)\n", r.below_i1n,
                    c.sand.friction.i_1n);
        CHECK(r.below_i1n >= 10);  // the regularised branch itself was compared, not only the mu_inf law above it
    }
    if (c.sand.strain_rate_floor > 0) CHECK(r.floored > 0);  // the floor was read and is exercised
}

}  // namespace

TEST_CASE("cylinder-low: blockMesh, checkMesh Mesh OK, 2 geometric directions, equal wedge angles", "[openfoam]") {
    check_mesh("cylinder-low");
}
TEST_CASE("cylinder-tall: blockMesh, checkMesh Mesh OK, 2 geometric directions, equal wedge angles", "[openfoam]") {
    check_mesh("cylinder-tall");
}
TEST_CASE("ring: blockMesh, checkMesh Mesh OK, 2 geometric directions, equal wedge angles", "[openfoam]") {
    check_mesh("ring");
}

TEST_CASE("cylinder-low: setFields sand volume within 0.5% of the geometry", "[openfoam]") {
    check_sand_volume("cylinder-low");
}
TEST_CASE("cylinder-tall: setFields sand volume within 0.5% of the geometry", "[openfoam]") {
    check_sand_volume("cylinder-tall");
}
TEST_CASE("ring: setFields sand volume within 0.5% of the geometry", "[openfoam]") { check_sand_volume("ring"); }

#define GRANVISC_FOAM_RUN_TEST(CASE, MODEL)                                                        \
    TEST_CASE(CASE " " MODEL ": 10 interFoam steps with FPE trapping, nu = kernel(U, p) to 1e-10", \
              "[openfoam][run]") {                                                                 \
        check_run(CASE, MODEL, foam::Solver::inter_foam);                                          \
    }
GRANVISC_FOAM_RUN_TEST("cylinder-low", "dp")
GRANVISC_FOAM_RUN_TEST("cylinder-low", "mc")
GRANVISC_FOAM_RUN_TEST("cylinder-low", "mn")
GRANVISC_FOAM_RUN_TEST("cylinder-tall", "dp")
GRANVISC_FOAM_RUN_TEST("cylinder-tall", "mc")
GRANVISC_FOAM_RUN_TEST("cylinder-tall", "mn")
GRANVISC_FOAM_RUN_TEST("ring", "dp")
GRANVISC_FOAM_RUN_TEST("ring", "mc")
GRANVISC_FOAM_RUN_TEST("ring", "mn")

TEST_CASE("cylinder-low dp mu_i: 10 interFoam steps with FPE trapping, nu = kernel(U, p) to 1e-10", "[openfoam][run]") {
    check_run("cylinder-low", "dp", foam::Solver::inter_foam, rheology::FrictionLaw::mu_i);
}
TEST_CASE("cylinder-tall mn mu_i: 10 interFoam steps with FPE trapping, nu = kernel(U, p) to 1e-10",
          "[openfoam][run]") {
    check_run("cylinder-tall", "mn", foam::Solver::inter_foam, rheology::FrictionLaw::mu_i);
}

TEST_CASE("cylinder-low mn mu_i_regularised: 10 interFoam steps with FPE trapping, nu = kernel(U, p) to 1e-10",
          "[openfoam][run]") {
    check_run("cylinder-low", "mn", foam::Solver::inter_foam, rheology::FrictionLaw::mu_i_regularised);
}

TEST_CASE("ring mn: 10 multiphaseInterFoam steps with FPE trapping, nu = kernel(U, p) to 1e-10", "[openfoam][run]") {
    check_run("ring", "mn", foam::Solver::multiphase_inter_foam);
}

TEST_CASE("cylinder-low dp: Allrun on 2 processes runs with FPE trapping and reconstructs nu on every cell",
          "[openfoam][run]") {
    ft::require_openfoam();
    const collapse::CollapseCase c = test_case("cylinder-low", "dp");
    foam::OpenfoamOptions o;
    o.procs = 2;
    ft::fs::create_directories(ft::work_dir());
    const path dir = ft::work_dir() / "allrun-cylinder-low-dp-np2";
    foam::write_case(c, o, dir, true);
    ft::fs::copy_file(ft::plugin_library_path(), dir / "plugin" / "lib" / "libgranularViscosity.so",
                      ft::fs::copy_options::overwrite_existing);
    const std::string set = "foamDictionary system/controlDict -entry ";
    REQUIRE(ft::run(dir,
                    set + "adjustTimeStep -set no && " + set + "deltaT -set 0.002 && " + set + "endTime -set 0.01 && " +
                        set + "writeInterval -set 0.01",
                    "log.foamDictionary") == 0);
    const int rc = ft::run(dir, "./Allrun", "log.Allrun");
    INFO(ft::read_text(dir / "log.Allrun"));
    REQUIRE(rc == 0);
    const std::string log = ft::read_text(dir / "log.interFoam");
    CHECK(log.find("trapFpe: Floating point exception trapping enabled") != std::string::npos);
    CHECK(log.find("nProcs : 2") != std::string::npos);
    CHECK(ft::fs::is_directory(dir / "processor1"));
    const std::vector<path> times = ft::time_dirs(dir);
    REQUIRE(times.size() == 1);
    const std::vector<double> nu = ft::read_internal_field(times.back() / "nu1", 1);
    const foam::WedgeMesh m = foam::wedge_mesh(c, o);
    CHECK(nu.size() == static_cast<std::size_t>(m.n_r * m.n_z));
}

TEST_CASE("the plug-in refuses a missing pressure, a pressure not in Pa, a bad phi and an unknown friction law",
          "[openfoam][run]") {
    ft::require_openfoam();
    const collapse::CollapseCase c = test_case("cylinder-low", "dp");
    const path dir = prepare(c, foam::OpenfoamOptions{}, "refuse-cylinder-low-dp");
    const std::string entry = "sand/granularDruckerPragerCoeffs/";
    const std::string set = "foamDictionary constant/transportProperties -entry " + entry;
    REQUIRE(ft::run(dir, "foamDictionary system/controlDict -entry endTime -set 1e-5", "log.foamDictionary") == 0);
    struct Bad {
        std::string key, value, message;
    };
    for (const Bad& b :
         {Bad{"pName", "pNotThere", "no pressure field 'pNotThere' registered"},
          Bad{"pName", "alpha.sand", "a kinematic pressure p/rho cannot be used"},
          Bad{"phi", "95", "phi = 95 deg: expected in (0, 90) deg"},
          Bad{"friction", "muX", "friction: unknown friction law 'muX' (known: constant, muI, muIRegularised)"},
          Bad{"friction", "muI", "'mu2'"},                // muI without its coefficients
          Bad{"friction", "muIRegularised", "'muD'"}}) {  // and the regularised law
        REQUIRE(ft::run(dir,
                        "cp constant/transportProperties.orig constant/transportProperties 2>/dev/null || "
                        "cp constant/transportProperties constant/transportProperties.orig",
                        "log.cp") == 0);
        REQUIRE(ft::run(dir, set + b.key + " -set " + b.value, "log.foamDictionary") == 0);
        const int rc = ft::run(dir, "interFoam", "log.interFoam");
        const std::string log = ft::read_text(dir / "log.interFoam");
        INFO(b.key << " " << b.value << "\n" << log.substr(log.size() > 3000 ? log.size() - 3000 : 0));
        CHECK(rc != 0);
        CHECK(log.find(b.message) != std::string::npos);
        CHECK(ft::time_dirs(dir).empty());  // nothing was written
    }
}

TEST_CASE("a sand sheet sliding on the base decelerates at mu g in OpenFOAM too (the plug-in's wall viscosity), 5 mm",
          "[openfoam][run]") {
    // The exact test of tests/axisym ("Coulomb's sliding block") in the real engine: a DP sheet 10
    // mm thick, r in [0.8, 0.95] m, set sliding at U0 = 0.5 m/s (a boxToCell region added to the
    // written setFieldsDict); the plug-in evaluates nu on the wall faces from the wall's own shear
    // rate and pressure, so the base carries mu p (p of the sheet and of the 40 mm of air above it)
    // and the sheet yields as it stretches, u = U0 - a t, a = mu g (1 + 0.0028 + 0.0115)
    // (tests/axisym/helpers.hpp). Courant time stepping, dt <= 2e-4 s (momentumPredictor no), at
    // t = 0.01-0.06 s: the bound, 1e-2 m/s (2% of U0), is looser than granvisc's 2.5e-3. The lagged
    // viscosity of this time stepping gives a sheet that slows down too little friction (measured
    // 0.9% less than the base's Coulomb friction alone, so the sheet runs 7.5e-3 m/s ahead by
    // 0.06 s), as granvisc's own lagged viscosity does (solver.hpp) (the margins in tests/README.md;
    // the other configurations in examples/README.md, "accuracy_cost.py").
    // (At 1.67 mm the same Courant configuration lags by up to 0.022 m/s, and the reference's
    // maxCo 1 by 0.15 m/s: its relaxed viscous term; lib/axisym/README.md, "granvisc and OpenFOAM".)
    ft::require_openfoam();
    const collapse::CollapseCase c = granvisc::test::sliding_sheet_case();
    foam::OpenfoamOptions o;
    o.time_stepping = foam::TimeStepping::courant;
    const path dir = ft::work_dir() / "sliding-sheet";
    foam::write_case(c, o, dir, true);
    ft::fs::copy_file(ft::plugin_library_path(), dir / "plugin" / "lib" / "libgranularViscosity.so",
                      ft::fs::copy_options::overwrite_existing);
    const double u0 = granvisc::test::sheet_u0;
    {
        std::string dict = ft::read_text(dir / "system" / "setFieldsDict");
        const std::size_t end = dict.rfind(");");  // the end of the regions list
        REQUIRE(end != std::string::npos);
        dict.insert(end,
                    "    boxToCell\n    {\n        box (0.8 -1 0) (0.95 1 0.01);\n"
                    "        fieldValues ( volVectorFieldValue U (0.5 0 0) );\n    }\n");
        std::ofstream out(dir / "system" / "setFieldsDict");
        out << dict;
        REQUIRE(out.good());
    }
    REQUIRE(ft::run(dir, "blockMesh", "log.blockMesh") == 0);
    REQUIRE(ft::run(dir, "setFields", "log.setFields") == 0);
    {  // the sheet really set moving: U0 in its cells, 0 elsewhere
        const std::vector<double> u_start = ft::read_internal_field(dir / "0" / "U", 3);
        double u_max = 0;
        std::size_t moving = 0;
        for (std::size_t k = 0; k < u_start.size(); k += 3) {
            u_max = std::max(u_max, u_start[k]);
            if (u_start[k] > 0) ++moving;
        }
        CHECK(u_max == u0);
        CHECK(moving == 60);  // 30 x 2 cells of 5 mm
    }
    const int rc = ft::run(dir, "interFoam", "log.interFoam");
    const std::string log = ft::read_text(dir / "log.interFoam");
    INFO(log.substr(log.size() > 3000 ? log.size() - 3000 : 0));
    REQUIRE(rc == 0);
    const std::vector<path> times = ft::time_dirs(dir);
    REQUIRE(times.size() == 6);
    const foam::WedgeMesh m = foam::wedge_mesh(c, o);
    const double decel = granvisc::axisym::test::sliding_deceleration(
        std::sin(c.sand.friction.phi), c.gravity, c.sand.rho, c.geometry.h0, c.air.rho,
        c.geometry.domain_z - c.geometry.h0, 0.5 * (granvisc::test::sheet_middle_lo + granvisc::test::sheet_middle_hi));
    double worst = 0;
    for (const path& t : times) {
        const std::vector<double> a = ft::read_internal_field(t / "alpha.sand", 1);
        const std::vector<double> u = ft::read_internal_field(t / "U", 3, a.size());
        double su = 0, sa = 0;  // sand-weighted radial velocity of the middle, r in [0.85, 0.90]
        for (int j = 0; j < m.n_z; ++j)
            for (int i = 0; i < m.n_r; ++i) {
                const double r = (i + 0.5) * c.numerics.cell;
                const std::size_t k = static_cast<std::size_t>(j) * m.n_r + i;  // blockMesh: r fastest
                if (r > granvisc::test::sheet_middle_lo && r < granvisc::test::sheet_middle_hi) {
                    su += a[k] * r * u[3 * k];
                    sa += a[k] * r;
                }
            }
        REQUIRE(sa > 0);  // sand in the middle: the comparison is made
        const double time = std::stod(t.filename().string());
        const double err = std::fabs(su / sa - (u0 - decel * time));
        std::printf("sliding sheet, OpenFOAM, t = %.2f s: u = %.5f m/s, exact U0 - a t = %.5f m/s\n", time, su / sa,
                    u0 - decel * time);
        REQUIRE(std::isfinite(err));
        worst = std::max(worst, err);
    }
    CHECK(worst < 1e-2);
}

TEST_CASE(
    "cylinder-low dp, courant time stepping at 10 mm: to 0.5 s in Courant-sized steps, sand conserved, deposit as "
    "granvisc's",
    "[openfoam][run]") {
    ft::require_openfoam();
    collapse::CollapseCase c = test_case("cylinder-low", "dp");
    c.numerics.cell = 0.01;
    // maxCo 1 (the OpenFOAM case's Courant number is per face, granvisc's the sum over the
    // components): the configuration whose sand conservation and deposit the bounds below measure
    c.numerics.max_courant = 1.0;
    foam::OpenfoamOptions o;
    o.time_stepping = foam::TimeStepping::courant;
    const path dir = prepare(c, o, "courant-cylinder-low-dp");
    REQUIRE(ft::run(dir, "postProcess -func writeCellVolumes -time 0", "log.writeCellVolumes") == 0);
    const int rc = ft::run(dir, "interFoam", "log.interFoam");
    const std::string log = ft::read_text(dir / "log.interFoam");
    INFO(log.substr(log.size() > 3000 ? log.size() - 3000 : 0));
    REQUIRE(rc == 0);
    // the step: max_dt = 5 ms as maxDeltaT, then the Courant number; the viscous limit
    // 0.5 cell^2 / nu_max = 5e-5 s would need 10000 steps
    CHECK(ft::read_text(dir / "system" / "controlDict").find("maxDeltaT       0.005;") != std::string::npos);
    const std::size_t steps = count(log, "\nTime = ");
    INFO("steps " << steps);
    CHECK(steps < 1000);
    const std::vector<path> times = ft::time_dirs(dir);
    REQUIRE(!times.empty());
    CHECK(std::stod(times.back().filename().string()) == Approx(c.numerics.t_end));

    const std::vector<double> v = ft::read_internal_field(dir / "0" / "V", 1);
    const std::vector<double> a0 = ft::read_internal_field(dir / "0" / "alpha.sand", 1, v.size());
    const std::vector<double> a1 = ft::read_internal_field(times.back() / "alpha.sand", 1, v.size());
    REQUIRE(a0.size() == v.size());
    REQUIRE(a1.size() == v.size());
    const double s0 = std::inner_product(a0.begin(), a0.end(), v.begin(), 0.0);
    const double s1 = std::inner_product(a1.begin(), a1.end(), v.begin(), 0.0);
    CHECK(std::fabs(s1 / s0 - 1) < 1e-6);

    // the deposit h(r) against granvisc's module: the 2, 5, 10 and 20 mm contours within 5%.
    // blockMesh numbers the one block's cells r fastest, as granvisc's grid does, so the
    // module's own deposit_profile reads OpenFOAM's alpha. (The 1 mm front is a tenth of a cell
    // here: OpenFOAM's film of sand thinner than a cell puts it about 8% further. Measured with
    // the wall rule: 0.0, +2.4, +4.4, +2.2% at the 2, 5, 10, 20 mm contours.)
    const axisym::Grid g = collapse::case_grid(c);
    REQUIRE(a1.size() == g.cells());
    const std::vector<double> h_of = axisym::deposit_profile(g, a1);
    collapse::RunSettings settings;
    settings.diagnostics = axisym::DiagnosticSet::from_names({"profiles"});
    const collapse::RunResult r = collapse::run_collapse(c, rheology::Surface::drucker_prager, settings);
    REQUIRE(r.completed());
    for (double level : {0.002, 0.005, 0.01, 0.02}) {
        const double r_of = axisym::runout_radius(g, h_of, level), r_gv = axisym::runout_radius(g, r.h_final, level);
        INFO("contour " << level << " m: OpenFOAM " << r_of << " m, granvisc " << r_gv << " m");
        CHECK(std::fabs(r_gv / r_of - 1) < 0.05);
    }
}

TEST_CASE(
    "cylinder-low made Newtonian at 5 mm: OpenFOAM's viscous-limit run and granvisc's module give the same current",
    "[openfoam][run]") {
    // nu_min = nu_max = 0.01 m^2/s (up to 1e-7): a viscous gravity current, no yield surface, no
    // pressure dependence. OpenFOAM in its accurate configuration (momentum predictor, dt <= 0.5
    // cell^2 / nu = 1.25 ms, ~430 steps) against granvisc at its defaults: the h = 1, 2, 5, 10 and
    // 20 mm contours within 2% at t = 0.1 and 0.2 s (looser: granvisc's 5 ms steps in the
    // release) and within 1% at 0.5 s. The granular DP case on the same
    // mesh differs by up to 2.6% at the body (lib/axisym/README.md, "granvisc and OpenFOAM").
    ft::require_openfoam();
    collapse::CollapseCase c = test_case("cylinder-low", "dp");
    c.sand.nu_min = 0.01;
    c.sand.nu_max = 0.0100001;
    const path dir = prepare(c, foam::OpenfoamOptions{}, "newtonian-cylinder-low");
    const int rc = ft::run(dir, "interFoam", "log.interFoam");
    const std::string log = ft::read_text(dir / "log.interFoam");
    INFO(log.substr(log.size() > 3000 ? log.size() - 3000 : 0));
    REQUIRE(rc == 0);
    INFO("steps " << count(log, "\nTime = "));

    const axisym::Grid g = collapse::case_grid(c);
    collapse::RunSettings settings;
    settings.diagnostics = axisym::DiagnosticSet::from_names({"profiles"});
    const collapse::RunResult r = collapse::run_collapse(c, rheology::Surface::drucker_prager, settings);
    REQUIRE(r.completed());
    for (const collapse::ProfileSnapshot& s : r.snapshots) {
        const std::string time = s.label == "end" ? "0.5" : s.label.substr(2);
        const std::vector<double> a = ft::read_internal_field(dir / time / "alpha.sand", 1, g.cells());
        REQUIRE(a.size() == g.cells());
        const std::vector<double> h_of = axisym::deposit_profile(g, a);
        const double bound = s.label == "end" ? 0.01 : 0.02;
        for (double level : {0.001, 0.002, 0.005, 0.01, 0.02}) {
            const double r_of = axisym::runout_radius(g, h_of, level), r_gv = axisym::runout_radius(g, s.h, level);
            INFO(s.label << ", contour " << level << " m: OpenFOAM " << r_of << " m, granvisc " << r_gv << " m");
            CHECK(std::fabs(r_gv / r_of - 1) < bound);
        }
    }
    CHECK(r.snapshots.size() == 3);  // t = 0.1, 0.2 and the end
}
