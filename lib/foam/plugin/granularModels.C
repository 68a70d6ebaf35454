/*---------------------------------------------------------------------------*\
  granvisc OpenFOAM plug-in: the run-time selectable granular viscosity
  models, one per yield surface of granvisc's registry that names a plug-in
  model (registry.hpp: openfoam_model).

Classes
    Foam::viscosityModels::granularDruckerPrager   (paper eqs. 23-24: y = mu)
    Foam::viscosityModels::granularMohrCoulomb     (eqs. 25-28: y(theta))
    Foam::viscosityModels::granularMatsuokaNakai   (eqs. 29-34: y(theta))

Description
    Each model only chooses the yield surface; the equations, the
    coefficients and the pressure lookup are granularViscosity's
    (granularViscosity.H).  In transportProperties, in the phase's
    dictionary:

        transportModel  granularDruckerPrager;
        granularDruckerPragerCoeffs
        {
            phi     36.5;                      // [deg]
            rho     [1 -3 0 0 0 0 0] 1430;     // [kg/m^3]
            nuMin   [0 2 -1 0 0 0 0] 1e-05;    // [m^2/s]
            nuMax   [0 2 -1 0 0 0 0] 1;        // [m^2/s]
            pMin    [1 -1 -2 0 0 0 0] 0;       // [Pa]
        }

    granularMatsuokaNakaiCoeffs may also hold "calibration isochoric;" (the
    default, eq. 34) or "calibration meridian;".

    A new surface registered in registry.hpp with a plug-in model name gets
    its model from one more makeGranularViscosityModel line below.
\*---------------------------------------------------------------------------*/

#include "granularViscosity.H"
#include "addToRunTimeSelectionTable.H"

// The class Model (run-time name from the registry) on the yield surface
// granvisc::rheology::Surface::surface
#define makeGranularViscosityModel(Model, surface)                            \
namespace Foam                                                                \
{                                                                             \
namespace viscosityModels                                                     \
{                                                                             \
    class Model                                                               \
    :                                                                         \
        public granularViscosity                                              \
    {                                                                         \
    public:                                                                   \
                                                                              \
        TypeName                                                              \
        (                                                                     \
            granvisc::rheology::info                                          \
            (                                                                 \
                granvisc::rheology::Surface::surface                          \
            ).openfoam_model                                                  \
        );                                                                    \
                                                                              \
        Model                                                                 \
        (                                                                     \
            const word& name,                                                 \
            const dictionary& viscosityProperties,                            \
            const volVectorField& U,                                          \
            const surfaceScalarField& phi                                     \
        )                                                                     \
        :                                                                     \
            granularViscosity                                                 \
            (                                                                 \
                typeName,                                                     \
                granvisc::rheology::Surface::surface,                         \
                name,                                                         \
                viscosityProperties,                                          \
                U,                                                            \
                phi                                                           \
            )                                                                 \
        {}                                                                    \
                                                                              \
        virtual ~Model() = default;                                           \
    };                                                                        \
                                                                              \
    defineTypeNameAndDebug(Model, 0);                                         \
    addToRunTimeSelectionTable(viscosityModel, Model, dictionary);            \
}                                                                             \
}


makeGranularViscosityModel(granularDruckerPrager, drucker_prager)
makeGranularViscosityModel(granularMohrCoulomb, mohr_coulomb)
makeGranularViscosityModel(granularMatsuokaNakai, matsuoka_nakai)


// ************************************************************************* //
