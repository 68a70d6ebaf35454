/*---------------------------------------------------------------------------*\
  granvisc OpenFOAM plug-in: Drucker-Prager granular viscosity, run-time
  selectable as "transportModel granularDruckerPrager;" (see granularDruckerPrager.H).
\*---------------------------------------------------------------------------*/

#include "granularDruckerPrager.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(granularDruckerPrager, 0);
    addToRunTimeSelectionTable(viscosityModel, granularDruckerPrager, dictionary);
}
}

Foam::viscosityModels::granularDruckerPrager::granularDruckerPrager
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    granularViscosity
    (
        typeName,
        granvisc::rheology::Surface::drucker_prager,
        name,
        viscosityProperties,
        U,
        phi
    )
{}
