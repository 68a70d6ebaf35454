/*---------------------------------------------------------------------------*\
  granvisc OpenFOAM plug-in: Drucker-Prager granular viscosity.

Class
    Foam::viscosityModels::granularDruckerPrager

Description
    nu = clamp(p y / (2 ||D|| rho), nuMin, nuMax) on the Drucker-Prager yield
    surface (Rauter, Barker & Fellin 2020, eqs. 23-24: y = mu), ||D|| = sqrt(tr(dev(D)^2)/2)
    (eq. 8), evaluated by granvisc's rheology kernel; everything else
    (coefficients, pressure lookup) is in granularViscosity.H.

    transportProperties, in the phase's dictionary:
        transportModel  granularDruckerPrager;
        granularDruckerPragerCoeffs
        {
            phi     36.5;                      // [deg]
            rho     [1 -3 0 0 0 0 0] 1430;     // [kg/m^3]
            nuMin   [0 2 -1 0 0 0 0] 1e-05;    // [m^2/s]
            nuMax   [0 2 -1 0 0 0 0] 1;        // [m^2/s]
            pMin    [1 -1 -2 0 0 0 0] 0;       // [Pa]
        }

SourceFiles
    granularDruckerPrager.C
\*---------------------------------------------------------------------------*/

#ifndef granularDruckerPrager_H
#define granularDruckerPrager_H

#include "granularViscosity.H"

namespace Foam
{
namespace viscosityModels
{

class granularDruckerPrager
:
    public granularViscosity
{
public:

    TypeName("granularDruckerPrager");

    granularDruckerPrager
    (
        const word& name,
        const dictionary& viscosityProperties,
        const volVectorField& U,
        const surfaceScalarField& phi
    );

    virtual ~granularDruckerPrager() = default;
};

} // End namespace viscosityModels
} // End namespace Foam

#endif
