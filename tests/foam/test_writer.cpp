// granvisc foam tests: the case writer without OpenFOAM. Bad input is refused before anything
// is written (wedge angle outside (0, 10] deg, a cell that does not divide the domain, a model
// the plug-in lacks (von Mises), an existing non-empty folder without
// force); the case is complete; the plug-in sources in the case are the repository's files byte
// for byte.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <sys/wait.h>

#include "granvisc/foam/case_writer.hpp"
#include "granularCoeffs.H"
#include "granvisc/foam/dictionaries.hpp"
#include "granvisc/foam/plugin_sources.hpp"
#include "granvisc/rheology/well_posedness.hpp"

using namespace granvisc;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
    const fs::path p = fs::path(GRANVISC_FOAM_TEST_DIR) / name;
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

std::string slurp(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::set<std::string> entries(const fs::path& dir) {
    std::set<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
    return out;
}

collapse::CollapseCase coarse(const std::string& name) {
    collapse::CollapseCase c = collapse::preset(name);
    c.numerics.cell = 0.005;
    return c;
}

// Expect write_case to throw std::invalid_argument whose message contains `field`, and the
// parent folder to be exactly as before (nothing written, no staging folder left).
void expect_refused(const collapse::CollapseCase& c, const foam::OpenfoamOptions& o, const std::string& field) {
    const fs::path parent = scratch("refused");
    const fs::path dir = parent / "case";
    try {
        foam::write_case(c, o, dir, false);
        FAIL("write_case accepted a case it should refuse (" + field + ")");
    } catch (const std::invalid_argument& e) {
        INFO(e.what());
        CHECK(std::string(e.what()).find(field) != std::string::npos);
    }
    CHECK(entries(parent).empty());
}

}  // namespace

TEST_CASE("a wedge angle outside 0 < a <= 10 deg is refused before anything is written", "[writer]") {
    for (double deg : {0.0, -5.0, 10.5, 45.0, std::nan("")}) {
        foam::OpenfoamOptions o;
        o.wedge_angle = deg * M_PI / 180.0;
        expect_refused(coarse("cylinder-low"), o, "wedge_angle");
    }
    foam::OpenfoamOptions ten;
    ten.wedge_angle = 10.0 * M_PI / 180.0;
    CHECK_NOTHROW(foam::validate(ten));
}

TEST_CASE("a cell that does not divide the domain into whole cells is refused", "[writer]") {
    collapse::CollapseCase c = coarse("cylinder-low");
    c.numerics.cell = 0.0045;  // 0.5 m / 0.0045 m = 111.1 cells
    expect_refused(c, foam::OpenfoamOptions{}, "numerics.cell");
}

TEST_CASE("a surface the plug-in does not offer, or a regularised mu(I) without I_1^N, is refused", "[writer]") {
    collapse::CollapseCase vm = coarse("cylinder-low");
    vm.sand.surface = rheology::Surface::von_mises;
    vm.sand.tau_y = 100;
    expect_refused(vm, foam::OpenfoamOptions{}, "sand.surface");
    collapse::CollapseCase reg = coarse("cylinder-low");
    reg.sand.friction.law = rheology::FrictionLaw::mu_i_regularised;  // without I_1^N
    expect_refused(reg, foam::OpenfoamOptions{}, "i_1n");
    foam::OpenfoamOptions procs;
    procs.procs = 0;
    expect_refused(coarse("ring"), procs, "procs");
    CHECK_THROWS_WITH(rheology::from_name<foam::Solver>("pisoFoam"),
                      "unknown solver 'pisoFoam' (known: interFoam, multiphaseInterFoam)");
}

TEST_CASE("an existing non-empty folder is refused without force and left untouched", "[writer]") {
    const fs::path parent = scratch("existing");
    const fs::path dir = parent / "case";
    fs::create_directories(dir);
    { std::ofstream(dir / "keep.txt") << "mine"; }
    CHECK_THROWS_AS(foam::write_case(coarse("cylinder-low"), foam::OpenfoamOptions{}, dir, false),
                    std::invalid_argument);
    CHECK(entries(dir) == std::set<std::string>{"keep.txt"});
    CHECK(slurp(dir / "keep.txt") == "mine");
    CHECK(entries(parent) == std::set<std::string>{"case"});

    // with force the folder is replaced by the case
    foam::write_case(coarse("cylinder-low"), foam::OpenfoamOptions{}, dir, true);
    CHECK_FALSE(fs::exists(dir / "keep.txt"));
    CHECK(fs::exists(dir / "system" / "controlDict"));
    CHECK(entries(parent) == std::set<std::string>{"case"});
}

TEST_CASE("the case is complete: system, constant, 0, Allrun and the plug-in", "[writer]") {
    const fs::path parent = scratch("complete");
    for (foam::Solver s : {foam::Solver::inter_foam, foam::Solver::multiphase_inter_foam}) {
        foam::OpenfoamOptions o;
        o.solver = s;
        const fs::path dir = parent / rheology::name_of(s);
        const foam::WrittenCase w = foam::write_case(coarse("ring"), o, dir, false);
        for (const char* f :
             {"system/blockMeshDict", "system/controlDict", "system/fvSchemes", "system/fvSolution",
              "system/setFieldsDict", "system/decomposeParDict", "constant/transportProperties", "constant/g",
              "constant/hRef", "constant/turbulenceProperties", "0/U", "0/p_rgh", "0/alpha.sand", "Allrun", "Allclean",
              "plugin/Make/files", "plugin/Make/options", "plugin/include/granvisc/rheology/viscosity.hpp"}) {
            INFO(f);
            CHECK(fs::is_regular_file(dir / f));
        }
        CHECK(fs::exists(dir / "0/alpha.air") == (s == foam::Solver::multiphase_inter_foam));
        CHECK(fs::is_directory(dir / "plugin/lib"));
        CHECK((fs::status(dir / "Allrun").permissions() & fs::perms::owner_exec) != fs::perms::none);
        CHECK(w.cells_r == 120);  // 0.6 m / 5 mm
        CHECK(w.cells_z == 40);   // 0.2 m / 5 mm
        CHECK(slurp(dir / "system/controlDict").find(std::string("application     ") + rheology::name_of(s)) !=
              std::string::npos);
    }
    CHECK(entries(parent) == std::set<std::string>{"interFoam", "multiphaseInterFoam"});
}

TEST_CASE("the plug-in in the case is the repository's sources and kernel, byte for byte", "[writer]") {
    const fs::path src = fs::path(GRANVISC_SOURCE_DIR);
    std::set<std::string> expected;
    for (const auto& e : fs::recursive_directory_iterator(src / "lib/foam/plugin")) {
        const std::string rel = fs::relative(e.path(), src / "lib/foam/plugin").string();
        if (e.is_regular_file() && rel.find("lnInclude") == std::string::npos &&
            rel.find("linux64") == std::string::npos)
            expected.insert(rel);
    }
    for (const auto& e : fs::directory_iterator(src / "lib/rheology/include/granvisc/rheology"))
        expected.insert("include/granvisc/rheology/" + e.path().filename().string());

    std::set<std::string> embedded;
    for (std::size_t i = 0; i < foam::plugin_file_count(); ++i) {
        const foam::EmbeddedFile& f = foam::plugin_files()[i];
        embedded.insert(f.path);
        const std::string rel = f.path;
        const fs::path repo = rel.rfind("include/", 0) == 0 ? src / "lib/rheology/include" / rel.substr(8)
                                                            : src / "lib/foam/plugin" / rel;
        INFO(rel);
        CHECK(slurp(repo) == f.text);
    }
    CHECK(embedded == expected);
}

TEST_CASE("write interval: the greatest common divisor of the write times", "[writer]") {
    collapse::Numerics n;
    n.write_times = {0.1, 0.2, 0.5};
    CHECK(foam::write_interval(n) == Approx(0.1).epsilon(1e-12));
    n.write_times = {0.15, 0.5};
    CHECK(foam::write_interval(n) == Approx(0.05).epsilon(1e-12));
    n.write_times = {};
    n.t_end = 0.5;
    CHECK(foam::write_interval(n) == Approx(0.05).epsilon(1e-12));
}

TEST_CASE("transportProperties carries the sand's coefficients in kinematic units", "[writer]") {
    collapse::CollapseCase c = coarse("cylinder-tall");
    c.sand.surface = rheology::Surface::matsuoka_nakai;
    const std::string t = foam::transport_properties(c, foam::OpenfoamOptions{});
    CHECK(t.find("transportModel  granularMatsuokaNakai;") != std::string::npos);
    CHECK(t.find("phi             36.5;") != std::string::npos);
    CHECK(t.find("nuMin           [0 2 -1 0 0 0 0] 1e-05;") != std::string::npos);
    CHECK(t.find("nuMax           [0 2 -1 0 0 0 0] 1;") != std::string::npos);
    CHECK(t.find("rho             [1 -3 0 0 0 0 0] 1430;") != std::string::npos);
    CHECK(t.find("calibration     isochoric;") != std::string::npos);
    CHECK(t.find("nu              [0 2 -1 0 0 0 0] 1.48e-05;") != std::string::npos);
}

TEST_CASE("transportProperties: mu(I) with its coefficients, the constant law without them", "[writer]") {
    collapse::CollapseCase c = coarse("cylinder-low");
    CHECK(foam::transport_properties(c, foam::OpenfoamOptions{}).find("muS") == std::string::npos);
    c.sand.friction.law = rheology::FrictionLaw::mu_i;
    c.sand.friction.mu_s = 0.4;
    c.sand.friction.mu_2 = 0.65;
    c.sand.friction.i_0 = 0.3;
    c.sand.friction.grain_diameter = 7e-4;
    c.sand.friction.rho_s = 2650;
    const std::string t = foam::transport_properties(c, foam::OpenfoamOptions{});
    CHECK(t.find("friction        muI;") != std::string::npos);
    CHECK(t.find("muS             0.4;") != std::string::npos);
    CHECK(t.find("mu2             0.65;") != std::string::npos);
    CHECK(t.find("I0              0.3;") != std::string::npos);
    CHECK(t.find("d               [0 1 0 0 0 0 0] 7e-04;") != std::string::npos);
    CHECK(t.find("rhoS            [1 -3 0 0 0 0 0] 2650;") != std::string::npos);
    const fs::path dir = scratch("mu-i") / "case";
    CHECK_NOTHROW(foam::write_case(c, foam::OpenfoamOptions{}, dir, false));
    CHECK(slurp(dir / "constant" / "transportProperties") == t);
}

TEST_CASE("transportProperties: the regularised mu(I) with its coefficients and I_1^N to the last digit", "[writer]") {
    collapse::CollapseCase c = coarse("cylinder-low");
    rheology::FrictionParams& f = c.sand.friction;
    f.law = rheology::FrictionLaw::mu_i_regularised;
    f.mu_s = 0.342;
    f.mu_d = 0.557;
    f.mu_inf = 0.04;
    f.i_0 = 0.069;
    f.alpha_reg = 1.8;
    f.i_1n = rheology::well_posed_i1n(f);
    f.grain_diameter = 6e-4;
    f.rho_s = 2600;
    const std::string t = foam::transport_properties(c, foam::OpenfoamOptions{});
    CHECK(t.find("friction        muIRegularised;") != std::string::npos);
    CHECK(t.find("mu2") == std::string::npos);
    for (const char* line :
         {"muS             0.342;", "muD             0.557;", "muInf           0.04;", "I0              0.069;",
          "alphaReg        1.8;", "d               [0 1 0 0 0 0 0] 6e-04;", "rhoS            [1 -3 0 0 0 0 0] 2600;"}) {
        INFO(line);
        CHECK(t.find(line) != std::string::npos);
    }
    const auto at = t.find("I1N             ");
    REQUIRE(at != std::string::npos);
    const double i1n = std::stod(t.substr(at + 16, t.find(';', at) - at - 16));
    CHECK(i1n == f.i_1n);  // shortest round-trip form: the plug-in reads the same double
}

namespace {
/// "name<padding>[dims] " of a declared entry, as the plug-in's dictionaries align them.
/// The head of a parameter's entry: its OpenFOAM name, padded, and its unit's dimensions.
std::string entry_head(const rheology::Parameter& p, const foam::CoeffEntry& e) {
    std::string name = e.entry;
    name += std::string(name.size() < 16 ? 16 - name.size() : 1, ' ');
    int dims[7];
    REQUIRE(foam::dimensionsOf(p.unit, dims));
    if (foam::dimensionless(dims)) return name;
    std::string d = "[";
    for (int i = 0; i < 7; ++i) {
        if (i) d += ' ';
        d += std::to_string(dims[i]);
    }
    return name + d + "] ";
}
/// Where the entry that starts with `head` after `indent` is in `text` (npos when absent), and its value.
std::size_t find_entry(const std::string& text, const std::string& indent, const std::string& head, double& value) {
    const auto at = text.find("\n" + indent + head);
    if (at == std::string::npos) return at;
    const auto from = at + 1 + indent.size() + head.size();
    value = std::stod(text.substr(from, text.find(';', from) - from));
    return at;
}
}  // namespace

TEST_CASE("transportProperties: every declared entry, with its unit's dimensions, for the laws that read it, in order",
          "[writer]") {
    for (const rheology::FrictionLawInfo& law : rheology::friction_law_registry) {
        collapse::CollapseCase c = coarse("cylinder-low");
        c.sand.friction.law = law.law;
        c.sand.friction.i_1n = 0.0123;
        const std::string t = foam::transport_properties(c, foam::OpenfoamOptions{});
        rheology::ViscosityParams sand = c.sand;
        const std::vector<rheology::Parameter> rows = rheology::material_parameters(sand);
        std::set<std::string> entries;
        std::size_t last = 0;  // in the declared order, which the plug-in reads
        for (const foam::CoeffEntry& e : foam::sandCoeffs) {
            const rheology::Parameter* p = rheology::find_parameter(rows, e.parameter);
            INFO(law.name << ": " << e.parameter);
            REQUIRE(p != nullptr);  // every entry is a declared parameter
            CHECK(entries.insert(e.entry).second);
            double v = 0;
            const auto at = find_entry(t, "        ", entry_head(*p, e), v);  // in the sand's <model>Coeffs
            CHECK((at != std::string::npos) == foam::reads(e, *p, law.law));
            if (at == std::string::npos) continue;
            CHECK(v == p->typed());  // round trip; phi in deg
            CHECK(at > last);
            last = at;
        }
        // every declared parameter has its entry (tau_y: von Mises, which the plug-in does not offer)
        for (const rheology::Parameter& p : rows) {
            const bool has = std::any_of(std::begin(foam::sandCoeffs), std::end(foam::sandCoeffs),
                                         [&](const foam::CoeffEntry& e) { return p.name == e.parameter; });
            CHECK(has == (p.name != "tau_y"));
        }
        // the air phase: the case's declared entries (collapse/case.hpp)
        const std::string air = t.substr(t.find("\nair\n"));
        collapse::Air a = c.air;
        const std::vector<rheology::Parameter> air_rows = collapse::air_parameters(a);
        for (const foam::CoeffEntry& e : foam::airCoeffs) {
            INFO(e.parameter);
            const rheology::Parameter* p = rheology::find_parameter(air_rows, e.parameter);
            REQUIRE(p != nullptr);
            double v = 0;
            REQUIRE(find_entry(air, "    ", entry_head(*p, e), v) != std::string::npos);
            CHECK(v == p->typed());
        }
    }
}

TEST_CASE("maxDeltaT: the viscous limit viscous_number cell^2 / nu_max below max_dt", "[writer]") {
    foam::OpenfoamOptions o;
    o.viscous_number = 0.5;
    // 5 mm cells, nu_max = 1 m^2/s: 0.5 * 25e-6 / 1 = 1.25e-5 s
    CHECK(foam::max_delta_t(0.005, 1.0, 5e-3, o) == Approx(1.25e-5).epsilon(1e-14));
    CHECK(foam::max_delta_t(0.005, 1e-6, 5e-3, o) == 5e-3);  // a Newtonian-like cap: max_dt rules
    const std::string cd = foam::control_dict(coarse("cylinder-low"), o);
    CHECK(cd.find("maxDeltaT       1.25e-05;") != std::string::npos);
    o.viscous_number = 0;
    CHECK_THROWS_WITH(foam::validate(o), Catch::Contains("viscous_number"));
}

TEST_CASE("courant time stepping: no momentum predictor and maxDeltaT = max_dt (viscous-limit keeps both)",
          "[writer]") {
    foam::OpenfoamOptions o;
    CHECK(o.time_stepping == foam::TimeStepping::viscous_limit);
    collapse::CollapseCase c = coarse("cylinder-low");
    c.numerics.max_dt = 2e-4;  // above the viscous limit 0.5 cell^2 / nu_max at the coarse cell
    CHECK(foam::fv_solution(o).find("momentumPredictor yes;") != std::string::npos);
    CHECK(foam::control_dict(c, o).find("maxDeltaT       1.25e-05;") != std::string::npos);  // 0.5 cell^2 / nu_max
    o.time_stepping = foam::TimeStepping::courant;
    CHECK(foam::max_delta_t(0.005, 1.0, 5e-3, o) == 5e-3);
    CHECK(foam::max_delta_t(0.005, 1.0, 2e-4, o) == 2e-4);
    const std::string fs = foam::fv_solution(o);
    CHECK(fs.find("momentumPredictor no;") != std::string::npos);
    CHECK(fs.find("momentumPredictor yes;") == std::string::npos);
    const std::string cd = foam::control_dict(c, o);
    CHECK(cd.find("maxDeltaT       2e-04;") != std::string::npos);
    for (foam::TimeStepping t : {foam::TimeStepping::viscous_limit, foam::TimeStepping::courant})
        CHECK(rheology::from_name<foam::TimeStepping>(rheology::name_of(t)) == t);
    CHECK_THROWS_WITH(rheology::from_name<foam::TimeStepping>("fast"),
                      "unknown openfoam time step 'fast' (known: viscous-limit, courant)");
}

TEST_CASE("3D domains: the quarter and slope boxes, their patches, sand volumes and tilted gravity", "[writer][3d]") {
    const fs::path parent = scratch("domains");
    collapse::CollapseCase c = coarse("cylinder-low");
    c.numerics.cell = 0.01;
    foam::OpenfoamOptions q;
    q.domain = foam::Domain::quarter;
    const foam::WrittenCase wq = foam::write_case(c, q, parent / "quarter", false);
    CHECK(wq.domain == "quarter");
    CHECK(wq.cells_x == 50);
    CHECK(wq.cells_y == 50);
    CHECK(wq.cells_z == 20);
    CHECK(wq.cells == 50000);
    CHECK(wq.sand_volume == Approx(M_PI * 0.2 * 0.2 * 0.1 / 4).epsilon(1e-14));
    const std::string bq = slurp(parent / "quarter" / "system" / "blockMeshDict");
    CHECK(bq.find("(50 50 20)") != std::string::npos);
    CHECK(bq.find("symmetryX { type symmetryPlane; faces ((0 4 7 3)); }") != std::string::npos);
    CHECK(bq.find("symmetryY { type symmetryPlane; faces ((0 1 5 4)); }") != std::string::npos);
    CHECK(bq.find("wedge") == std::string::npos);
    CHECK(slurp(parent / "quarter" / "constant" / "g").find("(0 0 -9.81)") != std::string::npos);

    foam::OpenfoamOptions s;
    s.domain = foam::Domain::slope;
    s.slope.slope = 30.0 * M_PI / 180.0;
    s.slope.column = foam::ColumnShape::box;
    const foam::WrittenCase ws = foam::write_case(c, s, parent / "slope", false);
    // defaults from r0 = 0.2: width 0.4, centre 0.3, length 1.2, half width 0.4
    CHECK(ws.cells_x == 120);
    CHECK(ws.cells_y == 40);
    CHECK(ws.sand_volume == Approx(0.4 * 0.2 * 0.1).epsilon(1e-14));
    const std::string g = slurp(parent / "slope" / "constant" / "g");
    INFO(g);
    CHECK(g.find("value           (4.90") != std::string::npos);  // |g| sin 30 deg down the slope
    // hRef = H cos b / cos 2b: gh = 0 at the top's highest point
    const double h_ref = foam::h_ref_value(c, foam::with_defaults(s, c));
    const double gx = 9.81 * std::sin(s.slope.slope), gz = -9.81 * std::cos(s.slope.slope);
    const double gh_ref =
        gx * (std::fabs(gx) / 9.81) * h_ref + gz * (std::fabs(gz) / 9.81) * h_ref;  // g . (|g_i|/|g|) hRef
    CHECK(std::fabs(gz * c.geometry.domain_z - gh_ref) < 1e-12);
    CHECK(gx * 1.0 + gz * c.geometry.domain_z - gh_ref > 0);  // p >= 0 further along the top
    const std::string sf = slurp(parent / "slope" / "system" / "setFieldsDict");
    CHECK(sf.find("boxToCell") != std::string::npos);
    CHECK(sf.find(" -0.2 -0.2) (0.5 0.2 0.1);") != std::string::npos);  // x from column_x -+ r0, y -+ width/2

    // a ring on the slope, a slope of 45 deg, a column through the wall: refused
    collapse::CollapseCase ring = coarse("ring");
    ring.numerics.cell = 0.01;
    expect_refused(ring, s, "geometry.shape");
    foam::OpenfoamOptions steep = s;
    steep.slope.slope = M_PI / 4;
    expect_refused(c, steep, "geometry.slope_deg");
    foam::OpenfoamOptions tight = s;
    tight.slope.column_x = 0.15;
    expect_refused(c, tight, "geometry.column_x");
    foam::OpenfoamOptions odd = s;
    odd.slope.half_width = 0.405;
    expect_refused(c, odd, "numerics.cell");
}

TEST_CASE("decomposition: simple cuts the fewest faces, scotch by name, 0.orig, case.foam and the function object",
          "[writer][3d]") {
    collapse::CollapseCase c = coarse("cylinder-low");
    c.numerics.cell = 0.01;  // quarter 50 x 50 x 20
    foam::OpenfoamOptions o;
    o.domain = foam::Domain::quarter;
    o.procs = 4;  // cut faces: (2 2 1) 2 x 1000, (1 2 2) 1000 + 2500, (4 1 1) 3000
    CHECK(foam::decompose_par_dict(c, o).find("n               (2 2 1);") != std::string::npos);
    foam::OpenfoamOptions w;  // the wedge, 50 x 20 in one layer: (3 1 2) cuts 2 x 20 + 50, never y
    w.procs = 6;
    CHECK(foam::decompose_par_dict(c, w).find("n               (3 1 2);") != std::string::npos);
    o.procs = 6;
    o.decomposition = foam::Decomposition::scotch;
    const std::string ds = foam::decompose_par_dict(c, o);
    CHECK(ds.find("method          scotch;") != std::string::npos);
    CHECK(ds.find("numberOfSubdomains 6;") != std::string::npos);
    CHECK_THROWS_WITH(rheology::from_name<foam::Decomposition>("metis"),
                      "unknown decomposition 'metis' (known: simple, scotch)");

    const fs::path dir = scratch("orig") / "case";
    foam::write_case(c, o, dir, false);
    for (const char* f : {"U", "p_rgh", "alpha.sand"}) CHECK(slurp(dir / "0" / f) == slurp(dir / "0.orig" / f));
    CHECK(fs::is_regular_file(dir / "case.foam"));
    const std::string cd = slurp(dir / "system" / "controlDict");
    CHECK(cd.find("type            granularDiagnostics;") != std::string::npos);
    CHECK(cd.find("writeControl    writeTime;") != std::string::npos);
    foam::OpenfoamOptions off = o;
    off.diagnostics = false;
    CHECK(foam::control_dict(c, off).find("granularDiagnostics") == std::string::npos);
}

TEST_CASE("Allrun refuses a number of processes other than the case's, Allclean restores 0 from 0.orig",
          "[writer][3d]") {
    collapse::CollapseCase c = coarse("cylinder-low");
    c.numerics.cell = 0.01;
    foam::OpenfoamOptions o;
    o.domain = foam::Domain::quarter;
    o.procs = 2;
    const fs::path dir = scratch("allrun-np") / "case";
    foam::write_case(c, o, dir, false);
    auto run = [&](const std::string& args) {
        const std::string cmd = "cd '" + dir.string() + "' && ./Allrun " + args + " > out.txt 2> err.txt";
        const int status = std::system(cmd.c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
    };
    for (const char* bad : {"-np 4", "-np 1", "-np x", "-np", "--fast"}) {
        INFO(bad);
        CHECK(run(bad) == 2);
        const std::string err = slurp(dir / "err.txt");
        INFO(err);
        CHECK(std::count(err.begin(), err.end(), '\n') == 1);
        CHECK(err.rfind("Allrun: ", 0) == 0);
    }
    run("-np 4");
    CHECK(slurp(dir / "err.txt")
              .find("-np 4: the case is decomposed for 2 process(es) (numberOfSubdomains in "
                    "system/decomposeParDict); run ./Allrun -np 2, or write the case again with "
                    "granvisc collapse --procs 4") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "log.wmake"));  // refused before anything ran
    CHECK_FALSE(fs::exists(dir / "constant" / "polyMesh"));

    // Allclean: results removed, 0 restored
    fs::create_directories(dir / "0.01");
    fs::create_directories(dir / "1e-05");
    { std::ofstream(dir / "0" / "alpha.sand") << "modified"; }
    fs::create_directories(dir / "processor0");
    const std::string allclean = "cd '" + dir.string() + "' && ./Allclean";
    REQUIRE(std::system(allclean.c_str()) == 0);
    CHECK_FALSE(fs::exists(dir / "0.01"));
    CHECK_FALSE(fs::exists(dir / "1e-05"));
    CHECK(fs::exists(dir / "0.orig" / "U"));
    CHECK_FALSE(fs::exists(dir / "processor0"));
    CHECK(slurp(dir / "0" / "alpha.sand") == slurp(dir / "0.orig" / "alpha.sand"));
}
