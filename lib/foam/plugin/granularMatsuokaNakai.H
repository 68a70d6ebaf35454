/*---------------------------------------------------------------------------*\
  granvisc OpenFOAM plug-in: Matsuoka-Nakai granular viscosity.

Class
    Foam::viscosityModels::granularMatsuokaNakai

Description
    nu = clamp(p y / (2 ||D|| rho), nuMin, nuMax) on the Matsuoka-Nakai yield
    surface (Rauter, Barker & Fellin 2020, eqs. 29-34: y depends on the Lode angle), ||D|| = sqrt(tr(dev(D)^2)/2)
    (eq. 8), evaluated by granvisc's rheology kernel; everything else
    (coefficients, pressure lookup) is in granularViscosity.H.

    transportProperties, in the phase's dictionary:
        transportModel  granularMatsuokaNakai;
        granularMatsuokaNakaiCoeffs
        {
            phi     36.5;                      // [deg]
            rho     [1 -3 0 0 0 0 0] 1430;     // [kg/m^3]
            nuMin   [0 2 -1 0 0 0 0] 1e-05;    // [m^2/s]
            nuMax   [0 2 -1 0 0 0 0] 1;        // [m^2/s]
            pMin    [1 -1 -2 0 0 0 0] 0;       // [Pa]
            calibration isochoric;             // or meridian
        }

SourceFiles
    granularMatsuokaNakai.C
\*---------------------------------------------------------------------------*/

#ifndef granularMatsuokaNakai_H
#define granularMatsuokaNakai_H

#include "granularViscosity.H"

namespace Foam
{
namespace viscosityModels
{

class granularMatsuokaNakai
:
    public granularViscosity
{
public:

    TypeName("granularMatsuokaNakai");

    granularMatsuokaNakai
    (
        const word& name,
        const dictionary& viscosityProperties,
        const volVectorField& U,
        const surfaceScalarField& phi
    );

    virtual ~granularMatsuokaNakai() = default;
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
