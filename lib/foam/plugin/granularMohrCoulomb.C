/*---------------------------------------------------------------------------*\
  granvisc OpenFOAM plug-in: Mohr-Coulomb granular viscosity, run-time
  selectable as "transportModel granularMohrCoulomb;" (see granularMohrCoulomb.H).
\*---------------------------------------------------------------------------*/

#include "granularMohrCoulomb.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(granularMohrCoulomb, 0);
    addToRunTimeSelectionTable(viscosityModel, granularMohrCoulomb, dictionary);
}
}

Foam::viscosityModels::granularMohrCoulomb::granularMohrCoulomb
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
        granvisc::rheology::Surface::mohr_coulomb,
        name,
        viscosityProperties,
        U,
        phi
    )
{}
