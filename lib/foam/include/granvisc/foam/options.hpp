// granvisc foam: the knobs of an OpenFOAM case that granvisc's own collapse module does not have.
//
// The physics, geometry and numerics of a case come from granvisc::collapse::CollapseCase (one
// description feeds both writers); OpenfoamOptions only says how the axisymmetric problem is put
// into OpenFOAM: the wedge, the solver, the MPI decomposition and the output format.
//
// The wedge: an axisymmetric case is a single layer of cells spanning wedge_angle about the
// z axis, symmetric about the x-z plane (front patch at -wedge_angle/2, back at +wedge_angle/2),
// both of OpenFOAM type `wedge`. OpenFOAM accepts small angles only (its wedge treatment assumes
// sin(a) ~ a): (0, 10] deg are accepted here, 5 deg is customary.
// Angles in rad inside; the CLI takes --wedge-deg.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "granvisc/foam/domain.hpp"
#include "granvisc/rheology/constants.hpp"
#include "granvisc/rheology/names.hpp"

namespace granvisc::foam {

enum class Solver {
    inter_foam,            ///< interFoam: two phases sand + air, alpha.sand transported (MULES)
    multiphase_inter_foam  ///< multiphaseInterFoam: phases sand, air with alpha.sand, alpha.air
};

/// Its names (rheology/names.hpp): interFoam, multiphaseInterFoam.
const rheology::NameTable<Solver>& name_table(Solver);

/// How the OpenFOAM case limits its time step and treats the viscous term (their costs and
/// accuracies on the low cylinder: lib/foam/README.md):
///   viscous_limit  momentumPredictor yes, dt <= min(max_dt, viscous_number cell^2 / nu_max):
///                  the momentum equation solved every step, stable at any viscosity, but the
///                  step is tiny where nu = nu_max (~1e-6 s at 1.67 mm cells).
///   courant        momentumPredictor no, dt <= min(max_dt, max_courant cell / |U|): the
///                  velocity comes from the pressure corrector alone (its implicit part, A, holds
///                  the viscous diagonal), which stays stable at Courant 1 where the predictor
///                  blows up. Its error grows with the viscous number nu_max max_dt / cell^2:
///                  keep that below ~3 to resolve the release; the final deposit is less
///                  sensitive.
enum class TimeStepping { viscous_limit, courant };

/// Its names (rheology/names.hpp): viscous-limit, courant.
const rheology::NameTable<TimeStepping>& name_table(TimeStepping);

/// How decomposePar splits the mesh for --procs N: simple (a regular n_x x n_y x n_z split of
/// the box, the one that cuts the fewest faces; the wedge's single layer is never split) or
/// scotch (graph partitioning, balanced cells, any shape).
enum class Decomposition { simple, scotch };

/// Its names (rheology/names.hpp): simple, scotch.
const rheology::NameTable<Decomposition>& name_table(Decomposition);

constexpr double max_wedge_angle = 10.0 * rheology::pi / 180.0;  ///< largest wedge_angle accepted [rad]

struct OpenfoamOptions {
    double wedge_angle = 5.0 * rheology::pi / 180.0;  ///< total wedge opening angle [rad]; (0, 10 deg]
    Solver solver = Solver::inter_foam;               ///< the solver Allrun runs
    int procs = 1;                                    ///< MPI ranks (decomposePar + mpirun in Allrun); [1, 4096]
    int write_precision = 12;  ///< significant digits of written fields (17: exact doubles); [6, 17]
    double initial_dt = 1e-6;  ///< first time step [s], then adjusted (see max_delta_t); > 0
    /// Viscous stability number C of the time-step limit dt <= C cell^2 / nu_max [-]; (0, 10];
    /// used with TimeStepping::viscous_limit only.
    /// interFoam and multiphaseInterFoam limit dt by the Courant number only, but treat part of
    /// the viscous term, div(mu dev2(T(grad U))), explicitly: with nu up to nu_max = 1 m^2/s
    /// steps above ~cell^2/nu_max blow up (at 5 mm cells, maxCo 1 alone gives dt ~ 2 ms and the
    /// sand leaves the domain by t = 0.1 s; C = 1 stays stable). The paper (section 4) takes the
    /// viscosity into the stability criterion likewise (time steps ~1e-6 s at 1.67 mm cells).
    double viscous_number = 0.5;
    TimeStepping time_stepping = TimeStepping::viscous_limit;  ///< see TimeStepping
    bool write_inputs = false;      ///< plug-in writes the D and p it used (D_nu1, p_nu1): for checks
    Domain domain = Domain::wedge;  ///< the mesh: the wedge, the 3D quarter or the slope (domain.hpp)
    SlopeScene slope;               ///< Domain::slope only
    Decomposition decomposition = Decomposition::simple;  ///< decomposePar's method
    /// controlDict runs the plug-in's granularDiagnostics function object (Lode angle, stress
    /// ratios, dissipation by Lode angle, shear bands; lib/foam/plugin/granularDiagnostics.H).
    bool diagnostics = true;
};

/// Throws std::invalid_argument naming the field, its value and the range (degrees for angles).
void validate(const OpenfoamOptions& o);

/// The largest time step OpenFOAM may take [s]: min(max_dt, viscous_number cell^2 / nu_max) with
/// viscous_limit, max_dt with courant (the Courant number limits it further in both).
double max_delta_t(double cell, double nu_max, double max_dt, const OpenfoamOptions& o);

}  // namespace granvisc::foam
