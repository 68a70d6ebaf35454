// bench_linear: the two linear systems of one real collapse step (the low cylinder, DP, the
// momentum system with its extrapolated initial guess and the pressure system from phi = 0),
// solved by granvisc's own preconditioned CG and, when the build found them, by hypre 2.26
// (Struct PFMG / SMG for the pressure, BoomerAMG for both, systems mode for the coupled u-w
// momentum) and PETSc 3.18 (CG + GAMG): iterations to ||r||_2 <= rel_tol ||b||_2 and the thread
// CPU time of the setup and of the solve (best of --repeat). Not part of ctest
// (tests/bench/README.md).
//   bench_linear CELL [--t T] [--courant C] [--max-dt S] [--repeat K] [--method NAME ...]
//                     [--system momentum|pressure] [--dump FILE] [--load FILE]
//                     [--momentum-tol TOL] [--pressure-tol TOL] [--p-sweeps N] [--m-sweeps N]
//                     [--p-scale S] [--m-scale S] [--p-wlevels N] [--m-wlevels N]
// The collapse runs with the case's time-step rule (max_courant, max_dt) to time T (default
// 0.1 s, no write times); the systems are those of the next step. A method runs inside a
// function named solve_<method> (for valgrind --toggle-collect).
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "granvisc/collapse/run.hpp"
#include "granvisc/axisym/linear_solver.hpp"
#include "granvisc/axisym/momentum.hpp"
#include "granvisc/axisym/projection.hpp"
#include "granvisc/axisym/solver.hpp"
#include "granvisc/axisym/threads.hpp"

#if GRANVISC_BENCH_HYPRE
#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <HYPRE_struct_ls.h>
#endif
#if GRANVISC_BENCH_PETSC
#include <petscksp.h>
#endif
#if GRANVISC_BENCH_HYPRE || GRANVISC_BENCH_PETSC
#include <mpi.h>
#endif

using namespace granvisc;
using axisym::Csr;

namespace {

double cpu_now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct System {
    const char* name = "";
    Csr a;
    std::vector<double> b, x0;
    std::vector<axisym::UnknownKey> keys;
    axisym::LinearSolverOptions options;
    int nr = 0, nz = 0;  // grid (the pressure's cells)
};

struct Result {
    int iterations = 0;
    double residual = 0, setup_s = 0, solve_s = 0;
};

double true_residual(const System& s, const std::vector<double>& x) {
    double rr = 0, bb = 0;
    for (int i = 0; i < s.a.n; ++i) {
        double v = s.b[i];
        for (std::int64_t k = s.a.ptr[i]; k < s.a.ptr[i + 1]; ++k) v -= s.a.val[k] * x[s.a.col[k]];
        rr += v * v;
        bb += s.b[i] * s.b[i];
    }
    return std::sqrt(rr / bb);
}

/// The systems in a binary file (both binaries of a comparison then solve the very same ones).
void save(const std::string& path, const System& m, const System& p) {
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw std::runtime_error("bench_linear: cannot write " + path);
    auto put = [&](const auto& v) { std::fwrite(v.data(), sizeof(v[0]), v.size(), f); };
    for (const System* s : {&m, &p}) {
        const std::int64_t n = s->a.n, nnz = s->a.nnz(), dims[2] = {s->nr, s->nz};
        std::fwrite(&n, sizeof n, 1, f);
        std::fwrite(&nnz, sizeof nnz, 1, f);
        std::fwrite(dims, sizeof dims, 1, f);
        put(s->a.ptr);
        put(s->a.col);
        put(s->a.val);
        put(s->a.diag);
        put(s->b);
        put(s->x0);
        put(s->keys);
    }
    std::fclose(f);
}

void load(const std::string& path, System& m, System& p) {
    FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) throw std::runtime_error("bench_linear: cannot read " + path);
    auto get = [&](auto& v, std::size_t n) {
        v.resize(n);
        if (std::fread(v.data(), sizeof(v[0]), n, f) != n) throw std::runtime_error("bench_linear: short file " + path);
    };
    for (System* s : {&m, &p}) {
        std::int64_t n = 0, nnz = 0, dims[2] = {0, 0};
        if (std::fread(&n, sizeof n, 1, f) != 1 || std::fread(&nnz, sizeof nnz, 1, f) != 1 ||
            std::fread(dims, sizeof dims, 1, f) != 1)
            throw std::runtime_error("bench_linear: short file " + path);
        s->a.n = static_cast<int>(n);
        s->nr = static_cast<int>(dims[0]);
        s->nz = static_cast<int>(dims[1]);
        const auto un = static_cast<std::size_t>(n), unz = static_cast<std::size_t>(nnz);
        get(s->a.ptr, un + 1);
        get(s->a.col, unz);
        get(s->a.val, unz);
        get(s->a.diag, un);
        get(s->b, un);
        get(s->x0, un);
        get(s->keys, un);
    }
    std::fclose(f);
}

/// The own solver's per-step work: LinearSolver::solve (the preconditioner's update from the new
/// values, then CG); its construction (the pattern's analysis, once per run) is outside.
__attribute__((noinline)) Result solve_own(const System& s, axisym::LinearSolver& ls) {
    Result r;
    std::vector<double> x = s.x0;
    const double t1 = cpu_now();
    const axisym::SolveStats st = ls.solve(s.a, s.b, x);
    r.solve_s = cpu_now() - t1;
    r.iterations = st.iterations;
    r.residual = true_residual(s, x);
    return r;
}

#if GRANVISC_BENCH_HYPRE
void check(HYPRE_Int err, const char* what) {
    if (err) {
        char msg[256];
        HYPRE_DescribeError(err, msg);
        std::fprintf(stderr, "bench_linear: %s: hypre error %d (%s)\n", what, int(err), msg);
        HYPRE_ClearAllErrors();
    }
}

/// The pressure system on a Struct grid (5-point, symmetric storage) and PCG with PFMG or SMG.
__attribute__((noinline)) Result solve_hypre_struct(const System& s, bool smg, int relax, int rap) {
    Result r;
    const int nr = s.nr, nz = s.nz;
    HYPRE_StructGrid grid;
    HYPRE_StructGridCreate(MPI_COMM_SELF, 2, &grid);
    HYPRE_Int lo[2] = {0, 0}, hi[2] = {nr - 1, nz - 1};
    HYPRE_StructGridSetExtents(grid, lo, hi);
    HYPRE_StructGridAssemble(grid);
    HYPRE_StructStencil st;
    HYPRE_StructStencilCreate(2, 5, &st);
    HYPRE_Int off[5][2] = {{0, 0}, {-1, 0}, {1, 0}, {0, -1}, {0, 1}};
    for (int e = 0; e < 5; ++e) HYPRE_StructStencilSetElement(st, e, off[e]);
    HYPRE_StructMatrix A;
    HYPRE_StructMatrixCreate(MPI_COMM_SELF, grid, st, &A);
    HYPRE_StructMatrixInitialize(A);
    std::vector<double> v(static_cast<std::size_t>(nr) * nz * 5, 0.0);
    for (int j = 0; j < nz; ++j)
        for (int i = 0; i < nr; ++i) {
            const int row = j * nr + i;
            double* e = &v[static_cast<std::size_t>(row) * 5];
            for (std::int64_t k = s.a.ptr[row]; k < s.a.ptr[row + 1]; ++k) {
                const int c = s.a.col[k];
                const int slot = c == row ? 0 : c == row - 1 ? 1 : c == row + 1 ? 2 : c == row - nr ? 3 : 4;
                e[slot] = s.a.val[k];
            }
        }
    HYPRE_Int ent[5] = {0, 1, 2, 3, 4};
    HYPRE_StructMatrixSetBoxValues(A, lo, hi, 5, ent, v.data());
    HYPRE_StructMatrixAssemble(A);
    HYPRE_StructVector b, x;
    HYPRE_StructVectorCreate(MPI_COMM_SELF, grid, &b);
    HYPRE_StructVectorCreate(MPI_COMM_SELF, grid, &x);
    HYPRE_StructVectorInitialize(b);
    HYPRE_StructVectorInitialize(x);
    HYPRE_StructVectorSetBoxValues(b, lo, hi, const_cast<double*>(s.b.data()));
    HYPRE_StructVectorSetBoxValues(x, lo, hi, const_cast<double*>(s.x0.data()));
    HYPRE_StructVectorAssemble(b);
    HYPRE_StructVectorAssemble(x);
    HYPRE_StructSolver pcg, pc;
    HYPRE_StructPCGCreate(MPI_COMM_SELF, &pcg);
    HYPRE_StructPCGSetTol(pcg, s.options.rel_tol);
    HYPRE_StructPCGSetTwoNorm(pcg, 1);
    HYPRE_StructPCGSetMaxIter(pcg, 500);
    if (smg) {
        HYPRE_StructSMGCreate(MPI_COMM_SELF, &pc);
        HYPRE_StructSMGSetMaxIter(pc, 1);
        HYPRE_StructSMGSetTol(pc, 0.0);
        HYPRE_StructSMGSetZeroGuess(pc);
        HYPRE_StructSMGSetNumPreRelax(pc, 1);
        HYPRE_StructSMGSetNumPostRelax(pc, 1);
        HYPRE_StructPCGSetPrecond(pcg, HYPRE_StructSMGSolve, HYPRE_StructSMGSetup, pc);
    } else {
        HYPRE_StructPFMGCreate(MPI_COMM_SELF, &pc);
        HYPRE_StructPFMGSetMaxIter(pc, 1);
        HYPRE_StructPFMGSetTol(pc, 0.0);
        HYPRE_StructPFMGSetZeroGuess(pc);
        HYPRE_StructPFMGSetRelaxType(pc,
                                     relax);  // 1: weighted Jacobi, 2: red-black GS (symmetric), 3: non-symmetric RB
        HYPRE_StructPFMGSetRAPType(pc, rap);  // 0: Galerkin, 1: non-Galerkin 5-point
        HYPRE_StructPFMGSetNumPreRelax(pc, 1);
        HYPRE_StructPFMGSetNumPostRelax(pc, 1);
        HYPRE_StructPCGSetPrecond(pcg, HYPRE_StructPFMGSolve, HYPRE_StructPFMGSetup, pc);
    }
    const double t0 = cpu_now();
    check(HYPRE_StructPCGSetup(pcg, A, b, x), "StructPCGSetup");
    const double t1 = cpu_now();
    check(HYPRE_StructPCGSolve(pcg, A, b, x), "StructPCGSolve");
    r.solve_s = cpu_now() - t1;
    r.setup_s = t1 - t0;
    HYPRE_Int its = 0;
    HYPRE_StructPCGGetNumIterations(pcg, &its);
    r.iterations = int(its);
    std::vector<double> xs(s.x0.size());
    HYPRE_StructVectorGetBoxValues(x, lo, hi, xs.data());
    r.residual = true_residual(s, xs);
    HYPRE_StructPCGDestroy(pcg);
    if (smg) HYPRE_StructSMGDestroy(pc);
    else HYPRE_StructPFMGDestroy(pc);
    HYPRE_StructVectorDestroy(b);
    HYPRE_StructVectorDestroy(x);
    HYPRE_StructMatrixDestroy(A);
    HYPRE_StructStencilDestroy(st);
    HYPRE_StructGridDestroy(grid);
    return r;
}

/// Any system as an IJ (ParCSR) matrix and PCG with BoomerAMG; systems mode with the unknowns'
/// components as functions (the momentum's u and w).
__attribute__((noinline)) Result solve_boomeramg(const System& s, bool systems, int coarsen, int interp, double strong,
                                                 int agg_levels) {
    Result r;
    const int n = s.a.n;
    HYPRE_IJMatrix ij;
    HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &ij);
    HYPRE_IJMatrixSetObjectType(ij, HYPRE_PARCSR);
    std::vector<HYPRE_Int> sizes(n);
    for (int i = 0; i < n; ++i) sizes[i] = HYPRE_Int(s.a.ptr[i + 1] - s.a.ptr[i]);
    HYPRE_IJMatrixSetRowSizes(ij, sizes.data());
    HYPRE_IJMatrixInitialize(ij);
    std::vector<HYPRE_BigInt> rows(n), cols(s.a.col.begin(), s.a.col.end());
    for (int i = 0; i < n; ++i) rows[i] = i;
    HYPRE_IJMatrixSetValues(ij, n, sizes.data(), rows.data(), cols.data(), s.a.val.data());
    HYPRE_IJMatrixAssemble(ij);
    HYPRE_ParCSRMatrix A;
    HYPRE_IJMatrixGetObject(ij, reinterpret_cast<void**>(&A));
    HYPRE_IJVector ib, ix;
    HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &ib);
    HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &ix);
    HYPRE_IJVectorSetObjectType(ib, HYPRE_PARCSR);
    HYPRE_IJVectorSetObjectType(ix, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(ib);
    HYPRE_IJVectorInitialize(ix);
    HYPRE_IJVectorSetValues(ib, n, rows.data(), s.b.data());
    HYPRE_IJVectorSetValues(ix, n, rows.data(), s.x0.data());
    HYPRE_IJVectorAssemble(ib);
    HYPRE_IJVectorAssemble(ix);
    HYPRE_ParVector b, x;
    HYPRE_IJVectorGetObject(ib, reinterpret_cast<void**>(&b));
    HYPRE_IJVectorGetObject(ix, reinterpret_cast<void**>(&x));
    HYPRE_Solver pcg, amg;
    HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &pcg);
    HYPRE_PCGSetTol(pcg, s.options.rel_tol);
    HYPRE_PCGSetTwoNorm(pcg, 1);
    HYPRE_PCGSetMaxIter(pcg, 500);
    HYPRE_BoomerAMGCreate(&amg);
    HYPRE_BoomerAMGSetMaxIter(amg, 1);
    HYPRE_BoomerAMGSetTol(amg, 0.0);
    HYPRE_BoomerAMGSetCoarsenType(amg, coarsen);  // 6 Falgout, 8 PMIS, 10 HMIS
    HYPRE_BoomerAMGSetInterpType(amg, interp);    // 0 classical, 6 ext+i
    HYPRE_BoomerAMGSetStrongThreshold(amg, strong);
    HYPRE_BoomerAMGSetAggNumLevels(amg, agg_levels);
    HYPRE_BoomerAMGSetRelaxType(amg, 6);  // symmetric hybrid Gauss-Seidel: an SPD preconditioner
    HYPRE_BoomerAMGSetNumSweeps(amg, 1);
    HYPRE_BoomerAMGSetPrintLevel(amg, 0);
    if (systems) {
        // hypre takes the array and frees it (free(): a build without a device allocator)
        auto* dof = static_cast<HYPRE_Int*>(std::malloc(sizeof(HYPRE_Int) * std::size_t(n)));
        for (int i = 0; i < n; ++i) dof[i] = s.keys[i].component;
        HYPRE_BoomerAMGSetNumFunctions(amg, 2);
        HYPRE_BoomerAMGSetDofFunc(amg, dof);
    }
    HYPRE_PCGSetPrecond(pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                        reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg);
    const double t0 = cpu_now();
    check(HYPRE_ParCSRPCGSetup(pcg, A, b, x), "ParCSRPCGSetup");
    const double t1 = cpu_now();
    check(HYPRE_ParCSRPCGSolve(pcg, A, b, x), "ParCSRPCGSolve");
    r.solve_s = cpu_now() - t1;
    r.setup_s = t1 - t0;
    HYPRE_Int its = 0;
    HYPRE_PCGGetNumIterations(pcg, &its);
    r.iterations = int(its);
    std::vector<double> xs(n);
    HYPRE_IJVectorGetValues(ix, n, rows.data(), xs.data());
    r.residual = true_residual(s, xs);
    HYPRE_ParCSRPCGDestroy(pcg);
    HYPRE_BoomerAMGDestroy(amg);
    HYPRE_IJVectorDestroy(ib);
    HYPRE_IJVectorDestroy(ix);
    HYPRE_IJMatrixDestroy(ij);
    return r;
}
#endif

#if GRANVISC_BENCH_PETSC
__attribute__((noinline)) Result solve_gamg(const System& s, double threshold, int bs) {
    Result r;
    const int n = s.a.n;
    std::vector<PetscInt> ptr(s.a.ptr.begin(), s.a.ptr.end()), col(s.a.col.begin(), s.a.col.end());
    std::vector<PetscScalar> val(s.a.val.begin(), s.a.val.end());
    Mat A;
    MatCreateSeqAIJWithArrays(PETSC_COMM_SELF, n, n, ptr.data(), col.data(), val.data(), &A);
    if (bs > 1) MatSetBlockSize(A, bs);
    MatSetOption(A, MAT_SPD, PETSC_TRUE);
    Vec b, x;
    VecCreateSeqWithArray(PETSC_COMM_SELF, 1, n, s.b.data(), &b);
    std::vector<double> xs = s.x0;
    VecCreateSeqWithArray(PETSC_COMM_SELF, 1, n, xs.data(), &x);
    KSP ksp;
    KSPCreate(PETSC_COMM_SELF, &ksp);
    KSPSetOperators(ksp, A, A);
    KSPSetType(ksp, KSPCG);
    KSPSetNormType(ksp, KSP_NORM_UNPRECONDITIONED);
    KSPSetInitialGuessNonzero(ksp, PETSC_TRUE);
    KSPSetTolerances(ksp, s.options.rel_tol, 1e-300, PETSC_DEFAULT, 500);
    PC pc;
    KSPGetPC(ksp, &pc);
    PCSetType(pc, PCGAMG);
    PetscReal th[1] = {threshold};
    PCGAMGSetThreshold(pc, th, 1);
    const double t0 = cpu_now();
    KSPSetUp(ksp);
    PCSetUp(pc);
    const double t1 = cpu_now();
    KSPSolve(ksp, b, x);
    r.solve_s = cpu_now() - t1;
    r.setup_s = t1 - t0;
    PetscInt its = 0;
    KSPGetIterationNumber(ksp, &its);
    r.iterations = int(its);
    r.residual = true_residual(s, xs);
    KSPDestroy(&ksp);
    VecDestroy(&b);
    VecDestroy(&x);
    MatDestroy(&A);
    return r;
}
#endif

void report(const System& s, const std::string& method, const std::function<Result()>& run, int repeat) {
    Result best;
    for (int k = 0; k < repeat; ++k) {
        const Result r = run();
        if (k == 0 || r.setup_s + r.solve_s < best.setup_s + best.solve_s) best = r;
    }
    std::printf("%-9s %-36s %8d %6d %10.2e %9.2f %9.2f %9.2f\n", s.name, method.c_str(), s.a.n, best.iterations,
                best.residual, best.setup_s * 1e3, best.solve_s * 1e3, (best.setup_s + best.solve_s) * 1e3);
    std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
    double cell = 2.5e-3, t_dump = 0.1, max_dt = 0, courant = 0;
    int repeat = 3;
    std::vector<std::string> methods;
    std::string only;        // "momentum" or "pressure": that system alone
    std::string dump, from;  // write the systems to / read them from a file
    axisym::SolverOptions so;
    for (int a = 1; a < argc; ++a) {
        const std::string s = argv[a];
        if (s == "--t" && a + 1 < argc) t_dump = std::atof(argv[++a]);
        else if (s == "--max-dt" && a + 1 < argc) max_dt = std::atof(argv[++a]);
        else if (s == "--courant" && a + 1 < argc) courant = std::atof(argv[++a]);
        else if (s == "--repeat" && a + 1 < argc) repeat = std::atoi(argv[++a]);
        else if (s == "--method" && a + 1 < argc) methods.emplace_back(argv[++a]);
        else if (s == "--system" && a + 1 < argc) only = argv[++a];
        else if (s == "--dump" && a + 1 < argc) dump = argv[++a];
        else if (s == "--load" && a + 1 < argc) from = argv[++a];
        else if (s == "--momentum-tol" && a + 1 < argc) so.momentum_solver.rel_tol = std::atof(argv[++a]);
        else if (s == "--pressure-tol" && a + 1 < argc) so.pressure_solver.rel_tol = std::atof(argv[++a]);
        else if ((s == "--p-sweeps" || s == "--m-sweeps") && a + 1 < argc)
            (s[2] == 'p' ? so.pressure_solver : so.momentum_solver).smoothing_sweeps = std::atoi(argv[++a]);
        else if ((s == "--p-scale" || s == "--m-scale") && a + 1 < argc)
            (s[2] == 'p' ? so.pressure_solver : so.momentum_solver).coarse_scale = std::atof(argv[++a]);
        else if ((s == "--p-wlevels" || s == "--m-wlevels") && a + 1 < argc)
            (s[2] == 'p' ? so.pressure_solver : so.momentum_solver).w_levels = std::atoi(argv[++a]);
        else if (std::atof(s.c_str()) > 0) cell = std::atof(s.c_str());
        else {
            std::fprintf(stderr, "bench_linear: '%s': expected a cell size in m or an option (see the source)\n",
                         s.c_str());
            return 2;
        }
    }
    auto wants = [&](const std::string& m) {
        return methods.empty() || std::find(methods.begin(), methods.end(), m) != methods.end();
    };
#if GRANVISC_BENCH_HYPRE || GRANVISC_BENCH_PETSC
    const double m0 = cpu_now();
    timespec w0{}, w1{};
    clock_gettime(CLOCK_MONOTONIC, &w0);
#if GRANVISC_BENCH_PETSC
    PetscInitialize(&argc, &argv, nullptr, nullptr);  // MPI_Init inside
#else
    MPI_Init(&argc, &argv);
#endif
    clock_gettime(CLOCK_MONOTONIC, &w1);
    std::printf("# MPI_Init%s in process: %.1f ms wall, %.1f ms CPU\n",
                GRANVISC_BENCH_PETSC ? " (PetscInitialize)" : "",
                1e3 * (double(w1.tv_sec - w0.tv_sec) + 1e-9 * double(w1.tv_nsec - w0.tv_nsec)), 1e3 * (cpu_now() - m0));
#endif
#if GRANVISC_BENCH_HYPRE
    HYPRE_Init();
#endif
    axisym::set_threads(1);
    collapse::CollapseCase c = collapse::preset("cylinder-low");
    c.numerics.cell = cell;
    if (max_dt > 0) c.numerics.max_dt = max_dt;
    if (courant > 0) c.numerics.max_courant = courant;
    const axisym::Grid g = collapse::case_grid(c);
    axisym::Materials m;
    m.sand = c.sand;
    m.sand.surface = rheology::Surface::drucker_prager;
    m.rho_air = c.air.rho;
    m.nu_air = c.air.nu;
    so.max_courant = c.numerics.max_courant;
    so.max_dt = c.numerics.max_dt;
    so.gravity = c.gravity;
    so.blowup_courant = 10 * so.max_courant;
    System mom, pre;
    mom.name = "momentum";
    pre.name = "pressure";
    if (from.empty()) {
        axisym::Simulation sim(g, m, so, collapse::initial_alpha(c, g));
        sim.initialise();
        // a shadow momentum stage that sees the last two steps, for the extrapolated initial guess
        axisym::Momentum shadow(g, so.momentum_solver);
        axisym::Projection pshadow(g, so.pressure_solver);
        double dt_prev = 0, t = 0;
        long steps = 0;
        for (;;) {
            const double dt = sim.stable_dt(dt_prev);
            const bool last = t + dt >= t_dump;
            if (t + 2 * dt >= t_dump) {  // the last two steps by stages, the shadow beside
                axisym::StepReport rep;
                sim.advect_interface(dt, rep);
                sim.update_properties();
                std::vector<double> u = sim.u(), w = sim.w();
                if (last) {
                    mom.a = shadow.system(sim.properties(), sim.p(), so.gravity, dt, true, so.advection, u, w);
                    mom.b = shadow.rhs();
                    mom.x0 = shadow.initial_guess();
                } else shadow.solve(sim.properties(), sim.p(), so.gravity, dt, true, so.advection, u, w);
                sim.momentum(dt);
                if (last) {
                    pre.a = pshadow.system(sim.properties(), dt, sim.u(), sim.w());
                    pre.b = pshadow.rhs();
                    pre.x0.assign(pre.b.size(), 0.0);
                    std::printf("# cell %.4g mm (%d x %d), step %ld at t = %.4g s, dt = %.3g s\n", cell * 1e3, g.nr,
                                g.nz, steps + 1, t, dt);
                    break;
                }
                sim.projection(dt);
            } else sim.step(dt);
            t += dt;
            ++steps;
            dt_prev = dt;
        }
        // keys as the solver stages number them (momentum.cpp, projection.cpp)
        for (int j = 0; j <= g.nz; ++j)
            for (int i = 0; i <= g.nr; ++i) {
                if (j < g.nz && i > 0 && i < g.nr) mom.keys.push_back({0, i, j});
                if (i < g.nr && g.w_free(j)) mom.keys.push_back({1, i, j});
            }
        for (int j = 0; j < g.nz; ++j)
            for (int i = 0; i < g.nr; ++i) pre.keys.push_back({0, i, j});
        pre.nr = mom.nr = g.nr;
        pre.nz = mom.nz = g.nz;
        if (!dump.empty()) save(dump, mom, pre);
    } else load(from, mom, pre);
    mom.options = so.momentum_solver;
    pre.options = so.pressure_solver;
    std::printf("%-9s %-36s %8s %6s %10s %9s %9s %9s\n", "system", "method", "unknowns", "its", "residual", "setup_ms",
                "solve_ms", "total_ms");
    for (const System* s : {&mom, &pre}) {
        if (!only.empty() && only != s->name) continue;
        if (wants("own")) {
            axisym::LinearSolver ls(s->a, s->keys, s->options);
            report(
                *s, "own multigrid CG", [&] { return solve_own(*s, ls); }, repeat);
        }
#if GRANVISC_BENCH_HYPRE
        if (s == &pre) {
            if (wants("pfmg"))
                report(
                    *s, "hypre PCG + PFMG (RB-GS, Galerkin)", [&] { return solve_hypre_struct(*s, false, 2, 0); },
                    repeat);
            if (wants("pfmg-j"))
                report(
                    *s, "hypre PCG + PFMG (Jacobi, Galerkin)", [&] { return solve_hypre_struct(*s, false, 1, 0); },
                    repeat);
            if (wants("pfmg-nong"))
                report(
                    *s, "hypre PCG + PFMG (RB-GS, 5-point)", [&] { return solve_hypre_struct(*s, false, 2, 1); },
                    repeat);
            if (wants("smg"))
                report(
                    *s, "hypre PCG + SMG", [&] { return solve_hypre_struct(*s, true, 0, 0); }, repeat);
        }
        if (wants("boomer"))
            report(
                *s, "hypre PCG + BoomerAMG (HMIS, ext+i)", [&] { return solve_boomeramg(*s, false, 10, 6, 0.25, 0); },
                repeat);
        if (wants("boomer-falgout"))
            report(
                *s, "hypre PCG + BoomerAMG (Falgout)", [&] { return solve_boomeramg(*s, false, 6, 0, 0.25, 0); },
                repeat);
        if (s == &mom && wants("boomer-sys"))
            report(
                *s, "hypre PCG + BoomerAMG systems", [&] { return solve_boomeramg(*s, true, 10, 6, 0.25, 0); }, repeat);
        if (s == &mom && wants("boomer-sys-falgout"))
            report(
                *s, "hypre PCG + BoomerAMG sys Falgout", [&] { return solve_boomeramg(*s, true, 6, 0, 0.25, 0); },
                repeat);
#endif
#if GRANVISC_BENCH_PETSC
        if (wants("gamg"))
            report(
                *s, "PETSc CG + GAMG", [&] { return solve_gamg(*s, 0.0, 1); }, repeat);
        if (wants("gamg-th"))
            report(
                *s, "PETSc CG + GAMG (threshold 0.05)", [&] { return solve_gamg(*s, 0.05, 1); }, repeat);
#endif
    }
#if GRANVISC_BENCH_PETSC
    PetscFinalize();
#elif GRANVISC_BENCH_HYPRE
    MPI_Finalize();
#endif
}
