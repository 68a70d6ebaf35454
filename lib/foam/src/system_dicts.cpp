// granvisc foam: system/ dictionaries (controlDict, fvSchemes, fvSolution, setFieldsDict,
// decomposeParDict); the mapping from CollapseCase is described in dictionaries.hpp.
#include <cmath>
#include <cstdint>
#include <numeric>

#include "format.hpp"
#include "granvisc/foam/box.hpp"
#include "granvisc/foam/dictionaries.hpp"

namespace granvisc::foam {

using detail::num;
using detail::vec;

double write_interval(const collapse::Numerics& n) {
    if (n.write_times.empty()) return n.t_end / 10.0;
    std::int64_t g = 0;
    for (double t : n.write_times) g = std::gcd(g, static_cast<std::int64_t>(std::llround(t * 1e6)));
    return g > 0 ? static_cast<double>(g) / 1e6 : n.t_end / 10.0;  // / 1e6, not * 1e-6: 0.1, not 0.09999999999999999
}

std::string control_dict(const collapse::CollapseCase& c, const OpenfoamOptions& o) {
    const collapse::Numerics& n = c.numerics;
    std::string s = detail::header("dictionary", "system", "controlDict");
    s += std::string("application     ") + rheology::name_of(o.solver) + ";\n\n";
    s += "startFrom       latestTime;\nstartTime       0;\nstopAt          endTime;\n";
    s += "endTime         " + num(n.t_end) + ";\n";
    const double dt_max = max_delta_t(n.cell, c.sand.nu_max, n.max_dt, o);
    s += "deltaT          " + num(std::fmin(o.initial_dt, dt_max)) + ";\n\n";
    s += "writeControl    adjustableRunTime;\n";
    s += "writeInterval   " + num(write_interval(n)) + ";\n";
    s += "purgeWrite      0;\nwriteFormat     ascii;\n";
    s += "writePrecision  " + std::to_string(o.write_precision) + ";\n";
    s += "writeCompression off;\ntimeFormat      general;\ntimePrecision   12;\n";
    s += "runTimeModifiable yes;\n\n";
    s += "adjustTimeStep  yes;\n";
    s += "maxCo           " + num(n.max_courant) + ";\n";
    s += "maxAlphaCo      " + num(n.max_courant) + ";\n";
    if (o.time_stepping == TimeStepping::viscous_limit)
        s += "// min(max_dt, viscous_number cell^2 / nu_max) = min(" + num(n.max_dt) + ", " + num(o.viscous_number) +
             " * " + num(n.cell) + "^2 / " + num(c.sand.nu_max) +
             "): the explicit part of the\n"
             "// viscous term limits the step where nu = nu_max (the Courant number alone does not)\n";
    else
        s += "// max_dt: the Courant number limits the step (momentumPredictor no, see fvSolution);\n"
             "// no viscous limit (granvisc collapse --openfoam-time-step courant)\n";
    s += "maxDeltaT       " + num(dt_max) + ";\n\n";
    s += "// granvisc's viscosity plug-in, built by Allrun (wmake libso in plugin/)\n";
    s += std::string("libs            (\"$FOAM_CASE/") + plugin_library + "\");\n";
    if (o.diagnostics)
        s += "\n// The paper's diagnostics from granvisc's kernel at every write time: fields lodeAngle [deg],\n"
             "// stressRatioMC, stressRatioMN; tables postProcessing/granularDiagnostics/<time>/\n"
             "// (dissipation.dat, summary.dat). See plugin/granularDiagnostics.H.\n"
             "functions\n{\n    granularDiagnostics\n    {\n"
             "        type            granularDiagnostics;\n"
             "        libs            (\"$FOAM_CASE/" +
             std::string(plugin_library) +
             "\");\n"
             "        writeControl    writeTime;\n"
             "        phase           sand;\n    }\n}\n";
    s += detail::footer();
    return s;
}

std::string fv_schemes(const OpenfoamOptions& /*o*/) {
    std::string s = detail::header("dictionary", "system", "fvSchemes");
    s += "ddtSchemes\n{\n    default         Euler;\n}\n\n"
         "gradSchemes\n{\n    default         Gauss linear;\n}\n\n"
         "divSchemes\n{\n"
         "    div(rhoPhi,U)   Gauss linearUpwind grad(U);\n"
         "    div(phi,alpha)  Gauss vanLeer;\n"
         "    div(phirb,alpha) Gauss linear;\n"
         "    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;\n}\n\n"
         "laplacianSchemes\n{\n    default         Gauss linear corrected;\n}\n\n"
         "interpolationSchemes\n{\n    default         linear;\n}\n\n"
         "snGradSchemes\n{\n    default         corrected;\n}\n";
    s += detail::footer();
    return s;
}

std::string fv_solution(const OpenfoamOptions& o) {
    std::string s = detail::header("dictionary", "system", "fvSolution");
    s += "solvers\n{\n";
    if (o.solver == Solver::inter_foam) {
        s += "    \"alpha.sand.*\"\n    {\n"
             "        nAlphaCorr      2;\n        nAlphaSubCycles 1;\n        cAlpha          1;\n"
             "        MULESCorr       yes;\n        nLimiterIter    3;\n"
             "        solver          smoothSolver;\n        smoother        symGaussSeidel;\n"
             "        tolerance       1e-08;\n        relTol          0;\n    }\n\n";
    } else {
        s += "    \"alpha.*\"\n    {\n        nAlphaSubCycles 2;\n        cAlpha          1;\n    }\n\n";
    }
    s += "    \"pcorr.*\"\n    {\n        solver          PCG;\n        preconditioner  DIC;\n"
         "        tolerance       1e-05;\n        relTol          0;\n    }\n\n"
         "    p_rgh\n    {\n        solver          GAMG;\n        smoother        DIC;\n"
         "        tolerance       1e-07;\n        relTol          0.01;\n    }\n\n"
         "    p_rghFinal\n    {\n        $p_rgh;\n        relTol          0;\n    }\n\n"
         "    \"U.*\"\n    {\n        solver          PBiCGStab;\n        preconditioner  DILU;\n"
         "        tolerance       1e-08;\n        relTol          0;\n    }\n}\n\n";
    const bool predictor = o.time_stepping == TimeStepping::viscous_limit;
    if (!predictor)
        s += "// momentumPredictor no: the velocity comes from the pressure corrector alone, which is\n"
             "// stable at the Courant limit where the predictor with nu up to nu_max is not\n";
    s += std::string("PIMPLE\n{\n    momentumPredictor ") + (predictor ? "yes" : "no") +
         ";\n    nOuterCorrectors 1;\n    nCorrectors     3;\n"
         "    nNonOrthogonalCorrectors 0;\n}\n\n"
         "relaxationFactors\n{\n    equations\n    {\n        \".*\"            1;\n    }\n}\n";
    s += detail::footer();
    return s;
}

std::string set_fields_dict(const collapse::CollapseCase& c, const OpenfoamOptions& o) {
    const collapse::Geometry& g = c.geometry;
    const bool multi = o.solver == Solver::multiphase_inter_foam;
    std::string s = detail::header("dictionary", "system", "setFieldsDict");
    s += "// The initial sand: cells whose centre lies in the column (cylinder, box) or annulus (ring).\n";
    s += "defaultFieldValues\n(\n    volScalarFieldValue alpha.sand 0\n";
    if (multi) s += "    volScalarFieldValue alpha.air 1\n";
    s += ");\n\nregions\n(\n";
    // the column's axis: the z axis (wedge, quarter) or the normal through (column_x, 0) (slope)
    const double x0 = o.domain == Domain::slope ? o.slope.column_x : 0.0;
    const std::string p1 = vec(x0, 0, -g.domain_z), p2 = vec(x0, 0, g.h0);
    if (o.domain == Domain::slope && o.slope.column == ColumnShape::box) {
        const double w = 0.5 * o.slope.column_width;
        s += "    boxToCell\n    {\n        box         " + vec(x0 - g.r0, -w, -g.domain_z) + " " +
             vec(x0 + g.r0, w, g.h0) + ";\n";
    } else if (g.shape == collapse::Shape::cylinder) {
        s += "    cylinderToCell\n    {\n        p1          " + p1 + ";\n        p2          " + p2 +
             ";\n        radius      " + num(g.r0) + ";\n";
    } else {
        s += "    cylinderAnnulusToCell\n    {\n        p1          " + p1 + ";\n        p2          " + p2 +
             ";\n        outerRadius " + num(g.outer_radius()) + ";\n        innerRadius " + num(g.r_inner) + ";\n";
    }
    s += "        fieldValues\n        (\n            volScalarFieldValue alpha.sand 1\n";
    if (multi) s += "            volScalarFieldValue alpha.air 0\n";
    s += "        );\n    }\n);\n";
    s += detail::footer();
    return s;
}

std::string decompose_par_dict(const collapse::CollapseCase& c, const OpenfoamOptions& o) {
    std::string s = detail::header("dictionary", "system", "decomposeParDict");
    s += "numberOfSubdomains " + std::to_string(o.procs) + ";\n\n";
    if (o.decomposition == Decomposition::scotch) {
        s += "// scotch: graph partitioning, balanced cells and few cut faces, for any mesh\nmethod          scotch;\n";
        s += detail::footer();
        return s;
    }
    // simple: n_x * n_y * n_z = procs cutting the fewest faces; the wedge's single layer of cells
    // (y) is never split
    long nx = 0, ny = 0, nz = 0;
    if (o.domain == Domain::wedge) {
        nx = c.numerics.cells_r(c.geometry), ny = 1, nz = c.numerics.cells_z(c.geometry);
    } else {
        const BoxMesh m = box_mesh(c, o);
        nx = m.nx, ny = m.ny, nz = m.nz;
    }
    int best[3] = {o.procs, 1, 1};
    long best_cut = -1;
    for (int a = 1; a <= o.procs; ++a) {
        if (o.procs % a) continue;
        for (int b = 1; b <= o.procs / a; ++b) {
            if ((o.procs / a) % b) continue;
            const int k = o.procs / a / b;
            if (ny == 1 && b != 1) continue;
            const long cut = (a - 1) * ny * nz + (b - 1) * nx * nz + (k - 1) * nx * ny;
            if (best_cut < 0 || cut < best_cut) {
                best_cut = cut;
                best[0] = a, best[1] = b, best[2] = k;
            }
        }
    }
    s += "method          simple;\n\n";
    s += "simpleCoeffs\n{\n    n               (" + std::to_string(best[0]) + " " + std::to_string(best[1]) + " " +
         std::to_string(best[2]) + ");\n    delta           0.001;\n}\n";
    s += detail::footer();
    return s;
}

}  // namespace granvisc::foam
