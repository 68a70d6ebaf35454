// granvisc foam tests against the real OpenFOAM v1912: the 3D domains (quarter, slope) and the
// plug-in's granularDiagnostics function object.
//
// For each 3D case at a coarse size (10 mm cells): blockMesh and checkMesh ("Mesh OK.", three
// geometric directions, the cell count), setFields' sand volume within 1% of the geometric one,
// then the same few fixed time steps serially and under `mpirun -np 2` (decomposePar,
// reconstructPar) with floating-point trapping on (FOAM_SIGFPE) and the linear solvers at
// tolerance 1e-12: the reconstructed parallel fields equal the serial ones to 1e-8 of their
// scale. Courant time stepping (momentumPredictor no), fixed 2 ms steps; the function object's
// shear-band rate lowered to 0.02 1/s, so that the first steps' slow sand has bands to count. In both runs the function
// object's fields (lodeAngle, stressRatioMC, stressRatioMN) and tables (dissipation.dat, summary.dat) at every step
// equal granvisc's kernel evaluated on OpenFOAM's own written U (grad(U) by postProcess, the same decomposition in
// parallel), p and alpha.sand to 1e-10.
//
// The quarter against the wedge: the low cylinder at 10 mm cells with Courant time stepping to
// its end; along the quarter's symmetry planes the runout (1 mm) and the deposit's 2-50 mm
// contours within 2% of the wedge's at the same cell size.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "granvisc/axisym/diagnostics.hpp"
#include "granvisc/axisym/grid.hpp"
#include "granvisc/foam/box.hpp"
#include "granvisc/foam/case_writer.hpp"
#include "granvisc/foam/dictionaries.hpp"
#include "granvisc/rheology/lode.hpp"
#include "granvisc/rheology/viscosity.hpp"
#include "openfoam_helpers.hpp"

using namespace granvisc;
namespace ft = granvisc::foam::test;
using ft::fs::path;

namespace {

constexpr double kDeg = 180.0 / M_PI;
constexpr int steps = 3;
constexpr double step_dt = 0.002;  // [s]
// ||D|| of a shear band in the function object and the check [1/s]: the sand of the first steps
// is slower than the default 1 1/s
constexpr double band_rate = 0.02;

const char* mpirun() { return "mpirun --allow-run-as-root --oversubscribe -np 2 "; }

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
    return n;
}

struct Case3d {
    std::string tag;
    collapse::CollapseCase c;
    foam::OpenfoamOptions o;
};

Case3d quarter_case() {
    Case3d k{"quarter", collapse::preset("cylinder-low"), {}};
    k.c.sand.surface = rheology::Surface::matsuoka_nakai;
    k.c.numerics.cell = 0.01;
    k.o.domain = foam::Domain::quarter;
    k.o.time_stepping = foam::TimeStepping::courant;  // momentumPredictor no: stable at 2 ms steps
    return k;
}

Case3d slope_case() {
    // a box column on a 25 deg slope, with mu(I) (none of the kernel's defaults), MC
    Case3d k{"slope", collapse::preset("cylinder-low"), {}};
    k.c.sand.surface = rheology::Surface::mohr_coulomb;
    k.c.sand.friction.law = rheology::FrictionLaw::mu_i;
    k.c.sand.friction.mu_s = 0.4;
    k.c.sand.friction.mu_2 = 0.65;
    k.c.sand.friction.i_0 = 0.3;
    k.c.sand.friction.grain_diameter = 7e-4;
    k.c.geometry.h0 = 0.08;
    k.c.geometry.r0 = 0.06;
    k.c.geometry.domain_z = 0.15;
    k.c.numerics.cell = 0.01;
    k.o.domain = foam::Domain::slope;
    k.o.slope.slope = 25.0 / kDeg;
    k.o.slope.column = foam::ColumnShape::box;
    k.o.slope.column_width = 0.1;
    k.o.slope.column_x = 0.1;
    k.o.slope.length = 0.4;
    k.o.slope.half_width = 0.12;
    k.o.time_stepping = foam::TimeStepping::courant;
    return k;
}

/// Write the case, install the library, mesh it, set the sand; the steps fixed and every one
/// written, at 17 digits; the linear solvers converged to 1e-12 (no relative tolerance).
path prepare(const Case3d& k, const std::string& tag, int procs) {
    ft::fs::create_directories(ft::work_dir());
    const path dir = ft::work_dir() / ("3d-" + k.tag + "-" + tag);
    foam::OpenfoamOptions o = k.o;
    o.write_precision = 17;
    o.procs = procs;
    foam::write_case(k.c, o, dir, true);
    ft::fs::copy_file(ft::plugin_library_path(), dir / "plugin" / "lib" / "libgranularViscosity.so",
                      ft::fs::copy_options::overwrite_existing);
    const std::string cd = "foamDictionary system/controlDict -entry ";
    const std::string fs = "foamDictionary system/fvSolution -entry solvers/";
    std::string set = cd + "adjustTimeStep -set no && " + cd + "deltaT -set " + std::to_string(step_dt) + " && " + cd +
                      "endTime -set " + std::to_string(steps * step_dt) + " && " + cd +
                      "writeControl -set timeStep && " + cd + "writeInterval -set 1 && " + cd +
                      "functions/granularDiagnostics/shearBandRate -add " + std::to_string(band_rate);
    for (const char* s : {"p_rgh", "p_rghFinal", "\\\"U.*\\\"", "\\\"pcorr.*\\\""})
        set += " && " + fs + s + "/tolerance -set 1e-12 && " + fs + s + "/relTol -set 0";
    REQUIRE(ft::run(dir, set, "log.foamDictionary") == 0);
    REQUIRE(ft::run(dir, "blockMesh", "log.blockMesh") == 0);
    REQUIRE(ft::run(dir, "checkMesh", "log.checkMesh") == 0);
    REQUIRE(ft::run(dir, "setFields", "log.setFields") == 0);
    REQUIRE(ft::run(dir, "postProcess -func writeCellVolumes -time 0", "log.writeCellVolumes") == 0);
    return dir;
}

void run_solver(const path& dir, int procs) {
    std::string cmd = procs == 1 ? "interFoam && postProcess -func 'grad(U)'"
                                 : std::string("decomposePar -force > log.decomposePar 2>&1 && ") + mpirun() +
                                       "interFoam -parallel && " + mpirun() +
                                       "postProcess -parallel -func 'grad(U)' > log.gradU 2>&1 && "
                                       "reconstructPar > log.reconstructPar 2>&1";
    const int rc = ft::run(dir, cmd, "log.interFoam");
    const std::string log = ft::read_text(dir / "log.interFoam");
    INFO(log.substr(log.size() > 3000 ? log.size() - 3000 : 0));
    REQUIRE(rc == 0);
    CHECK(log.find("trapFpe: Floating point exception trapping enabled") != std::string::npos);
    CHECK(count(log, "\nTime = ") >= static_cast<std::size_t>(steps));
    if (procs > 1) CHECK(log.find("nProcs : 2") != std::string::npos);
    REQUIRE(ft::time_dirs(dir).size() == static_cast<std::size_t>(steps));
}

std::map<std::string, double> read_summary(const path& file) {
    std::map<std::string, double> m;
    std::istringstream in(ft::read_text(file));
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream l(line);
        std::string key;
        double v = 0;
        l >> key >> v;
        m[key] = v;
    }
    return m;
}

std::vector<double> read_energies(const path& file) {
    std::vector<double> e;
    std::istringstream in(ft::read_text(file));
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream l(line);
        double lo = 0, hi = 0, energy = 0;
        l >> lo >> hi >> energy;
        e.push_back(energy);
    }
    return e;
}

double p99(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const std::size_t k = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(v.size()))) - 1;
    return v[std::min(k, v.size() - 1)];
}

/// The function object's fields and tables at every step against the kernel on OpenFOAM's U
/// (grad(U) by postProcess), p and alpha.sand.
void check_diagnostics(const path& dir, const collapse::CollapseCase& c) {
    rheology::ViscosityParams prm = c.sand;
    prm.friction.phi = (c.sand.friction.phi * kDeg) / kDeg;  // written in degrees
    rheology::ViscosityParams dp = prm, mc = prm, mn = prm;
    dp.surface = rheology::Surface::drucker_prager;
    mc.surface = rheology::Surface::mohr_coulomb;
    mn.surface = rheology::Surface::matsuoka_nakai;
    const std::vector<double> vol = ft::read_internal_field(dir / "0" / "V", 1);
    const std::size_t n = vol.size();
    std::vector<double> energy(12, 0.0);
    double worst_field = 0, worst_table = 0;
    std::size_t ratio_cells = 0;
    double last_band = 0;
    for (const path& t : ft::time_dirs(dir)) {
        const std::vector<double> g = ft::read_internal_field(t / "grad(U)", 9, n);
        const std::vector<double> p = ft::read_internal_field(t / "p", 1, n);
        const std::vector<double> a = ft::read_internal_field(t / "alpha.sand", 1, n);
        const std::vector<double> lode = ft::read_internal_field(t / "lodeAngle", 1, n);
        const std::vector<double> rmc = ft::read_internal_field(t / "stressRatioMC", 1, n);
        const std::vector<double> rmn = ft::read_internal_field(t / "stressRatioMN", 1, n);
        REQUIRE(g.size() == 9 * n);
        REQUIRE(lode.size() == n);
        std::vector<double> all_mc, all_mn;
        double band = 0, fast = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const double* u = &g[9 * i];  // xx xy xz yx yy yz zx zy zz
            const rheology::Sym3 d{u[0], u[4], u[8], 0.5 * (u[1] + u[3]), 0.5 * (u[2] + u[6]), 0.5 * (u[5] + u[7])};
            const rheology::DeviatoricInvariants inv = rheology::deviatoric_invariants(d);
            worst_field = std::max(worst_field, std::fabs(lode[i] - inv.theta * kDeg) / 30.0);
            if (a[i] > 0 && !inv.at_rest) {
                const double eta = prm.rho * rheology::kinematic_viscosity(prm, d, p[i]);
                int bin = static_cast<int>(std::floor((inv.theta * kDeg + 30.0) / 5.0));
                bin = std::clamp(bin, 0, 11);
                energy[bin] += step_dt * 4.0 * a[i] * eta * inv.norm * inv.norm * vol[i];
            }
            double e_mc = 0, e_mn = 0;
            if (a[i] >= 0.5) {
                if (inv.norm > band_rate) {
                    fast += vol[i];
                    if (std::fabs(inv.theta) < 5.0 / kDeg) band += vol[i];
                }
                const rheology::YieldViscosity y = rheology::yield_viscosity(dp, d, p[i]);
                if (!y.at_rest && y.eta > 0) {
                    e_mc = rheology::yield_viscosity(mc, d, p[i]).eta / y.eta;
                    e_mn = rheology::yield_viscosity(mn, d, p[i]).eta / y.eta;
                    all_mc.push_back(e_mc);
                    all_mn.push_back(e_mn);
                }
            }
            worst_field = std::max({worst_field, std::fabs(rmc[i] - e_mc), std::fabs(rmn[i] - e_mn)});
        }
        INFO(t.filename().string() << ": " << all_mc.size() << " ratio cells of " << n);
        REQUIRE(!all_mc.empty());
        const path post = dir / "postProcessing" / "granularDiagnostics" / t.filename();
        const std::vector<double> table = read_energies(post / "dissipation.dat");
        REQUIRE(table.size() == 12);
        double total = 0;
        for (double e : energy) total += e;
        REQUIRE(total > 0);
        for (int b = 0; b < 12; ++b) worst_table = std::max(worst_table, std::fabs(table[b] - energy[b]) / total);
        std::map<std::string, double> s = read_summary(post / "summary.dat");
        auto rel = [](double x, double ref) { return std::fabs(x - ref) / std::max(std::fabs(ref), 1e-300); };
        worst_table =
            std::max({worst_table, rel(s["energy_J"], total),
                      std::fabs(s["energy_fraction_lode_5deg"] - (energy[5] + energy[6]) / total),
                      rel(s["shear_band_volume_m3"] + 1e-300, band + 1e-300), rel(s["fast_sand_volume_m3"], fast),
                      rel(s["stress_ratio_mc_dp_max"], *std::max_element(all_mc.begin(), all_mc.end())),
                      rel(s["stress_ratio_mn_dp_max"], *std::max_element(all_mn.begin(), all_mn.end())),
                      rel(s["stress_ratio_mc_dp_p99"], p99(all_mc)), rel(s["stress_ratio_mn_dp_p99"], p99(all_mn))});
        CHECK(s["stress_ratio_cells"] == static_cast<double>(all_mc.size()));
        ratio_cells = all_mc.size();
        last_band = band;
        std::printf(
            "%s t = %s: energy %.6g J (%.4g at |theta| < 5 deg), shear bands %.4g m^3, MC/DP max %.5g p99 %.5g, "
            "MN/DP max %.5g p99 %.5g (%zu cells)\n",
            dir.filename().c_str(), t.filename().c_str(), total, (energy[5] + energy[6]) / total, band,
            *std::max_element(all_mc.begin(), all_mc.end()), p99(all_mc),
            *std::max_element(all_mn.begin(), all_mn.end()), p99(all_mn), all_mc.size());
    }
    std::printf("%s: function object vs kernel: fields %.3g, tables %.3g (relative)\n", dir.filename().c_str(),
                worst_field, worst_table);
    CHECK(ratio_cells > 100);  // the comparison is made on many cells
    CHECK(last_band > 0);      // and on shear bands
    CHECK(worst_field <= 1e-10);
    CHECK(worst_table <= 1e-10);
}

/// max |a - b| / max |a| over a field's values.
double field_difference(const path& a, const path& b, const std::string& name, int ncomp) {
    const std::vector<double> x = ft::read_internal_field(a / name, ncomp),
                              y = ft::read_internal_field(b / name, ncomp, x.size() / ncomp);
    REQUIRE(x.size() == y.size());
    double diff = 0, scale = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        diff = std::max(diff, std::fabs(x[i] - y[i]));
        scale = std::max(scale, std::fabs(x[i]));
    }
    REQUIRE(scale > 0);
    return diff / scale;
}

void check_3d_case(const Case3d& k) {
    ft::require_openfoam();
    const path serial = prepare(k, "serial", 1);
    {  // the mesh
        const std::string log = ft::read_text(serial / "log.checkMesh");
        INFO(log);
        CHECK(log.find("Mesh OK.") != std::string::npos);
        CHECK(log.find("Mesh has 3 geometric (non-empty/wedge) directions") != std::string::npos);
        const foam::BoxMesh m = foam::box_mesh(k.c, foam::with_defaults(k.o, k.c));
        CHECK(log.find("cells:            " + std::to_string(m.cells())) != std::string::npos);
    }
    {  // the sand
        const std::vector<double> v = ft::read_internal_field(serial / "0" / "V", 1);
        const std::vector<double> a = ft::read_internal_field(serial / "0" / "alpha.sand", 1, v.size());
        double sand = 0;
        for (std::size_t i = 0; i < v.size(); ++i) sand += a[i] * v[i];
        const double geometric = foam::sand_volume_in_mesh(k.c, foam::with_defaults(k.o, k.c));
        std::printf("%s: setFields sand volume %.8g m^3, geometric %.8g m^3 (%+.3g%%)\n", k.tag.c_str(), sand,
                    geometric, 100 * (sand / geometric - 1));
        CHECK(std::fabs(sand / geometric - 1) < 0.01);
    }
    run_solver(serial, 1);
    const path parallel = prepare(k, "parallel", 2);
    run_solver(parallel, 2);
    CHECK(ft::fs::is_directory(parallel / "processor1"));

    const path ts = ft::time_dirs(serial).back(), tp = ft::time_dirs(parallel).back();
    const double du = field_difference(ts, tp, "U", 3), dpr = field_difference(ts, tp, "p", 1),
                 da = field_difference(ts, tp, "alpha.sand", 1), dnu = field_difference(ts, tp, "nu1", 1);
    std::printf("%s: parallel (2) vs serial after %d steps: U %.3g, p %.3g, alpha %.3g, nu %.3g (of the field's max)\n",
                k.tag.c_str(), steps, du, dpr, da, dnu);
    CHECK(du < 1e-8);
    CHECK(dpr < 1e-8);
    CHECK(da < 1e-8);

    check_diagnostics(serial, k.c);
    check_diagnostics(parallel, k.c);
}

}  // namespace

TEST_CASE("3D quarter (mn, 10 mm): mesh, sand volume, serial = mpirun -np 2, diagnostics = kernel", "[openfoam][3d]") {
    check_3d_case(quarter_case());
}

TEST_CASE(
    "3D slope (box column, 25 deg, mc mu(I), 10 mm): mesh, sand volume, serial = mpirun -np 2, diagnostics = kernel",
    "[openfoam][3d]") {
    check_3d_case(slope_case());
}

namespace {

/// First radius where h falls below `level` going outward (linear between the points), as
/// axisym::runout_radius; the last radius when it never does.
double contour(const std::vector<double>& r, const std::vector<double>& h, double level) {
    std::size_t i0 = 0;
    while (i0 < h.size() && h[i0] < level) ++i0;
    for (std::size_t i = i0 + 1; i < h.size(); ++i)
        if (h[i] < level) return r[i - 1] + (h[i - 1] - level) / (h[i - 1] - h[i]) * (r[i] - r[i - 1]);
    return r.back();
}

}  // namespace

TEST_CASE("3D quarter against the wedge, low cylinder dp at 10 mm to the end: runout and contours within 2%",
          "[openfoam][3d]") {
    // Courant time stepping (the 10 mm wedge test's configuration), the same cell in both. The
    // contours are measured along the quarter's two symmetry planes (the rows of cells next to
    // them, at the radius of their centres), where the quarter and the wedge see the same
    // section; the area-equivalent radius sqrt(4 A / pi) of h >= level and the diagonal are
    // printed too (the Cartesian mesh carries the thin front further along its diagonal).
    ft::require_openfoam();
    collapse::CollapseCase c = collapse::preset("cylinder-low");
    c.sand.surface = rheology::Surface::drucker_prager;
    // GRANVISC_QUARTER_WEDGE_CELL=1/150 (as a number, in m) repeats it at a finer cell (the docs)
    const char* cell = std::getenv("GRANVISC_QUARTER_WEDGE_CELL");
    c.numerics.cell = cell && *cell ? std::stod(cell) : 0.01;
    c.numerics.write_times = {0.5};
    c.numerics.max_courant = 1.0;  // maxCo 1, the wedge test's configuration (the bound's margin)
    foam::OpenfoamOptions ow, oq;
    ow.time_stepping = oq.time_stepping = foam::TimeStepping::courant;
    oq.domain = foam::Domain::quarter;
    oq.procs = 2;
    ft::fs::create_directories(ft::work_dir());
    std::vector<double> h_w, h_x, h_y, h_d, r_w, r_x, r_d;
    const double h = c.numerics.cell;
    const int n = static_cast<int>(std::lround(c.geometry.domain_r / h));
    const int nz = static_cast<int>(std::lround(c.geometry.domain_z / h));
    for (const auto& [tag, o] : {std::pair<std::string, foam::OpenfoamOptions>{"wedge", ow}, {"quarter", oq}}) {
        const path dir = ft::work_dir() / ("3d-versus-" + tag);
        foam::write_case(c, o, dir, true);
        ft::fs::copy_file(ft::plugin_library_path(), dir / "plugin" / "lib" / "libgranularViscosity.so",
                          ft::fs::copy_options::overwrite_existing);
        const int rc = ft::run(dir, "./Allrun", "log.Allrun");
        INFO(ft::read_text(dir / "log.Allrun"));
        REQUIRE(rc == 0);
        const std::vector<path> times = ft::time_dirs(dir);
        REQUIRE(!times.empty());
        REQUIRE(std::stod(times.back().filename().string()) == Approx(c.numerics.t_end));
        const std::vector<double> a = ft::read_internal_field(times.back() / "alpha.sand", 1);
        if (tag == "wedge") {
            REQUIRE(a.size() == static_cast<std::size_t>(n * nz));
            for (int i = 0; i < n; ++i) {
                double s = 0;
                for (int l = 0; l < nz; ++l) s += a[static_cast<std::size_t>(l * n + i)];
                h_w.push_back(s * h);
                r_w.push_back((i + 0.5) * h);
            }
            continue;
        }
        REQUIRE(a.size() == static_cast<std::size_t>(n * n * nz));
        auto column = [&](int i, int j) {  // blockMesh: x fastest, then y, then z
            double s = 0;
            for (int l = 0; l < nz; ++l) s += a[static_cast<std::size_t>(i + n * (j + n * l))];
            return s * h;
        };
        std::vector<double> hq(static_cast<std::size_t>(n * n));
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) hq[static_cast<std::size_t>(i + n * j)] = column(i, j);
        for (int i = 0; i < n; ++i) {
            h_x.push_back(hq[static_cast<std::size_t>(i)]);
            h_y.push_back(hq[static_cast<std::size_t>(n * i)]);
            h_d.push_back(hq[static_cast<std::size_t>(i + n * i)]);
            r_x.push_back(std::hypot((i + 0.5) * h, 0.5 * h));
            r_d.push_back(std::sqrt(2.0) * (i + 0.5) * h);
        }
        r_x.resize(static_cast<std::size_t>(n));
        auto area_radius = [&](double level) {
            std::size_t k = 0;
            for (double v : hq) k += v >= level;
            return std::sqrt(4.0 * static_cast<double>(k) * h * h / M_PI);
        };
        for (double level : {c.runout_threshold, 0.002, 0.005, 0.01, 0.02, 0.05}) {
            const double rw = contour(r_w, h_w, level), rx = contour(r_x, h_x, level), ry = contour(r_x, h_y, level);
            const double rd = contour(r_d, h_d, level), ra = area_radius(level);
            std::printf(
                "quarter vs wedge, %g mm cells, h = %g mm: wedge %.4f m; quarter x-plane %.4f (%+.2f%%), y-plane "
                "%.4f (%+.2f%%), diagonal %.4f (%+.2f%%), area-equivalent %.4f (%+.2f%%)\n",
                h * 1e3, level * 1e3, rw, rx, 100 * (rx / rw - 1), ry, 100 * (ry / rw - 1), rd, 100 * (rd / rw - 1), ra,
                100 * (ra / rw - 1));
            CHECK(std::fabs(rx / rw - 1) < 0.02);
            CHECK(std::fabs(ry / rw - 1) < 0.02);
        }
    }
}
