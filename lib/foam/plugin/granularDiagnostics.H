/*---------------------------------------------------------------------------*\
  granvisc OpenFOAM plug-in: the paper's diagnostics of a granular flow as a
  function object (Rauter, Barker & Fellin 2020, section 4, Figs. 8-17).

Class
    Foam::functionObjects::granularDiagnostics

Description
    Evaluates granvisc's header-only rheology kernel on the run's own strain
    rate D = symm(fvc::grad(U)) (the gradient scheme of the case, as the
    viscosity plug-in takes it) and static pressure p [Pa], cell by cell, in
    any case whose sand phase uses one of the plug-in's viscosity models.
    ||D|| = sqrt(tr(dev(D)^2)/2) (paper eq. 8); theta is the Lode angle of D
    (eq. 12, in [-30, 30] deg).

    At every time step (execute): the power dissipated in the sand,
        P = alpha 4 eta ||D||^2 = alpha 2 eta dev(D):dev(D)   [W/m^3],
    eta = rho nu with nu the kernel's capped viscosity of the run's model at
    this D and p (what the plug-in gives the next step), times the cell
    volume and the step just taken (t_n - t_(n-1)), is added to the bin of
    the cell's theta: 12 bins of 5 deg over [-30, 30] deg.

    At every write time (write):
      - volScalarFields written into the time folder:
          lodeAngle      theta [deg] (0 where ||D|| = 0)
          stressRatioMC  ||T_dev|| of Mohr-Coulomb over that of Drucker-Prager
          stressRatioMN  ||T_dev|| of Matsuoka-Nakai over that of DP
        for the same D and p and the run's friction law (the ratio of the
        uncapped yield viscosities eta_MC/eta_DP), in sand cells
        (alpha >= sandFraction) that deform (||D|| > 0) and carry pressure
        (eta_DP > 0); 0 elsewhere.
      - postProcessing/<name>/<time>/dissipation.dat: per bin its edges
        [deg], the energy dissipated since the run started [J] and its share;
        postProcessing/<name>/<time>/summary.dat: the total energy, the share
        at |theta| < 5 deg (the two middle bins), the shear-band volume
        (sand cells with ||D|| > shearBandRate and |theta| <
        shearBandLode) and the volume of sand with ||D|| > shearBandRate
        [m^3, of the mesh: a quarter or half domain holds a quarter or half
        of the body], and the maximum and 99th percentile (the value at rank
        ceil(0.99 n) of the n sorted ratios) of both stress ratios.
    In parallel the sums are reduced over all processors and the ratios of
    all processors are gathered on the master for the percentile, so the
    tables equal those of a serial run of the same fields.  The energy is
    counted from the start of this run (a restarted run starts from 0).

    Usage (system/controlDict; granvisc's case writer adds it):
    \verbatim
    functions
    {
        granularDiagnostics
        {
            type            granularDiagnostics;
            libs            ("$FOAM_CASE/plugin/lib/libgranularViscosity.so");
            writeControl    writeTime;   // fields and tables at the write times
            phase           sand;        // its transportModel: a granular*
            // optional, with their defaults:
            // alpha           alpha.sand;  // alpha.<phase>
            // U               U;
            // p               p;           // the model's pName
            // sandFraction    0.5;         // alpha of a sand cell
            // shearBandRate   1;           // [1/s]
            // shearBandLode   5;           // [deg]
        }
    }
    \endverbatim
    The phase's coefficients are read from constant/transportProperties
    (interFoam's `phase { ... }` or multiphaseInterFoam's `phases (...)`)
    by the viscosity model's own constructor, so the diagnostics use exactly
    the parameters of the run.

SourceFiles
    granularDiagnostics.C
\*---------------------------------------------------------------------------*/

#ifndef granularDiagnostics_H
#define granularDiagnostics_H

#include "fvMeshFunctionObject.H"
#include "volFields.H"

#include "granvisc/rheology/params.hpp"
#include "granvisc/rheology/viscosity.hpp"

namespace Foam
{
namespace functionObjects
{

class granularDiagnostics
:
    public fvMeshFunctionObject
{
public:

    //- Bins of the dissipation histogram: 5 deg over [-30, 30] deg
    static const label nBins = 12;

private:

    // Private data

        word phaseName_;
        word alphaName_;
        word UName_;
        word pName_;
        scalar sandFraction_;
        scalar shearBandRate_;     // [1/s]
        scalar shearBandLode_;     // [rad]

        //- The run's kernel parameters (the phase's model, as it read them)
        granvisc::rheology::ViscosityParams prm_;

        //- Energy dissipated on this processor per bin since the start [J]
        List<scalar> energy_;

        //- Time index of the last accumulation (a step is counted once)
        label lastIndex_;


    // Private Member Functions

        //- The phase's dictionary in constant/transportProperties
        dictionary phaseDict() const;

        //- Parameters of the phase's model, read by the model itself
        void readModel();

        //- D = symm(grad U) of the current U
        tmp<volSymmTensorField> strainRate() const;


public:

    TypeName("granularDiagnostics");


    // Constructors

        granularDiagnostics
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );

        granularDiagnostics(const granularDiagnostics&) = delete;
        void operator=(const granularDiagnostics&) = delete;


    virtual ~granularDiagnostics() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        //- Add this step's dissipation
        virtual bool execute();

        //- Write the fields and the tables
        virtual bool write();
};


} // End namespace functionObjects
} // End namespace Foam

#endif
