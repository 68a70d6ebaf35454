/*---------------------------------------------------------------------------*\
  granvisc OpenFOAM plug-in: Matsuoka-Nakai granular viscosity, run-time
  selectable as "transportModel granularMatsuokaNakai;" (see granularMatsuokaNakai.H).
\*---------------------------------------------------------------------------*/

#include "granularMatsuokaNakai.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(granularMatsuokaNakai, 0);
    addToRunTimeSelectionTable(viscosityModel, granularMatsuokaNakai, dictionary);
}
}

Foam::viscosityModels::granularMatsuokaNakai::granularMatsuokaNakai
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
        granvisc::rheology::Surface::matsuoka_nakai,
        name,
        viscosityProperties,
        U,
        phi
    )
{}
