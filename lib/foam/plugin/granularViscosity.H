/*---------------------------------------------------------------------------*\
  granvisc OpenFOAM plug-in: the shared base of the granular viscosity models
  (Rauter, Barker & Fellin 2020, Computers and Geotechnics 122:103492).

Class
    Foam::viscosityModels::granularViscosity

Description
    Incompressible viscosityModel whose kinematic viscosity is granvisc's own
    header-only rheology kernel, evaluated cell by cell (never re-implemented):

        nu = clamp(eta/rho, nuMin, nuMax),  eta = p y(theta, mu) / (2 ||D||)
                                                   (paper eqs. 24, 28, 30)
        D  = symm(fvc::grad(U)),  ||D|| = sqrt(tr(dev(D)^2)/2)   (paper eq. 8)
        mu = sin(phi), or mu(I) = muS + (mu2 - muS) I/(I0 + I) with
             I = 2||D|| d / sqrt(p/rhoS)          (Jop et al. 2006),
        or the partially regularised mu(I)        (Barker & Gray 2017):
             (muS I0 + muD I + muInf I^2)/(I0 + I) for I >= I1N,
             sqrt(alphaReg / ln(A/I)) below, continuous at I1N

    The full tensor D goes to the kernel (MC and MN need its Lode angle), not
    OpenFOAM's strainRate() = sqrt(2)|D| = 2||D||.  The models
    granularDruckerPrager, granularMohrCoulomb and granularMatsuokaNakai
    (granularModels.C) only choose the yield surface.

    Coefficients (<model>Coeffs sub-dictionary of the phase; the material
    entries are read through granvisc's parameter table, its names, units
    and ranges, granvisc/rheology/material.hpp):
        phi        friction angle [deg], in (0, 90)
        friction   (optional, default constant) constant: mu = sin(phi) |
                   muI: mu(I), with the entries muS in (0, 1), mu2 in
                   (muS, 1), I0 > 0, d > 0 (grain diameter [m]) and
                   rhoS > 0 (grain density in I [kg/m^3]); phi is then unused |
                   muIRegularised: Barker & Gray's (2017) partially
                   regularised mu(I), with muS, I0, d and rhoS as muI and
                   muD in (muS, 1), muInf >= 0, alphaReg > 0 and I1N > 0
                   (granvisc writes the lower root of its well-posedness
                   condition C(I)); phi is then unused
        rho        bulk density [kg/m^3]; must equal the phase's rho if given
        nuMin      lower viscosity cap [m^2/s], >= 0
        nuMax      upper viscosity cap [m^2/s], > nuMin
        pMin       pressure floor [Pa], >= 0
        strainRateFloor (optional, default 0) ||D|| [1/s] at or below which
                   the sand is at rest (nu = nuMax), >= 0
        pName      pressure field (optional, default p): static pressure [Pa]
        calibration (MN only, optional) isochoric (eq. 34, default) | meridian
        writeInputs (optional, default false) also write the D and p used,
                   as D_<name> and p_<name>, for checking against the kernel

    The pressure lookup and its pitfalls, handled explicitly:
    1. p is looked up from the registry (U.db()) in correct(), never in the
       constructor: interFoam and multiphaseInterFoam build the mixture before
       p exists, and the mixture's constructor already calls correct().  So
       nu = nuMax (the kernel's value for a material at rest, U = 0 at the
       start of a collapse) is set at construction and kept, with a line in
       the log, while p is missing before the first time step; it is only
       used before the first correct() of the time loop, which precedes the
       first momentum equation.  A p missing at any later correct() is a
       FatalError (never a silent zero or a silent cap).
    2. p must be the static pressure in Pa.  A kinematic pressure (p/rho,
       [m^2/s^2], single-phase solvers) is refused with a FatalError.
    3. Before the first pressure solve p = p_rgh + rho*gh is the solver's
       initial guess, and with hRef = 0 it is negative (gh < 0 above z = 0).
       granvisc's case writer sets hRef to the top of the domain, so p = 0 at
       the open top and the initial guess is >= 0.  Whatever p is, the kernel
       floors it: p_eff = max(p, pMin) (a granular material carries no
       tension), so p <= 0 with D != 0 gives nuMin.  The number of cells with
       p < pMin is reported once, at the first correct(), so a wrong datum
       is visible in the log.
    The viscosity lags the solve by one outer corrector: correct() is called
    by the mixture before the momentum equation, with U and p of the previous
    iteration (with nOuterCorrectors 1: of the previous time step).

SourceFiles
    granularViscosity.C
\*---------------------------------------------------------------------------*/

#ifndef granularViscosity_H
#define granularViscosity_H

#include "viscosityModel.H"
#include "dimensionedScalar.H"
#include "volFields.H"

#include "granvisc/rheology/params.hpp"
#include "granularCoeffs.H"
#include "granvisc/rheology/registry.hpp"
#include "granvisc/rheology/viscosity.hpp"
#include "granvisc/rheology/batch.hpp"

namespace Foam
{

//- OpenFOAM's symmTensor (xx xy xz yy yz zz) as the kernel's Sym3
inline granvisc::rheology::Sym3 toGranvisc(const symmTensor& d)
{
    granvisc::rheology::Sym3 s;
    s.xx = d.xx();
    s.yy = d.yy();
    s.zz = d.zz();
    s.xy = d.xy();
    s.xz = d.xz();
    s.yz = d.yz();
    return s;
}

namespace viscosityModels
{

class granularViscosity
:
    public viscosityModel
{
    // Private data

        //- Name of the <model>Coeffs dictionary (the derived type's name)
        word modelType_;

        //- The surface this model evaluates
        granvisc::rheology::Surface surface_;

        dictionary coeffs_;

        //- The kernel's parameters (SI, phi in rad), validated by the kernel
        granvisc::rheology::ViscosityParams prm_;

        //- Name of the static pressure field [Pa]
        word pName_;

        //- Write the D and p used (debugging and tests)
        bool writeInputs_;

        //- Has correct() run (for the one-off report of floored pressures)
        bool corrected_;

        volScalarField nu_;

        //- The D and p used by the last correct() (only when writeInputs)
        autoPtr<volSymmTensorField> Dused_;
        autoPtr<volScalarField> pUsed_;


    // Private Member Functions

        //- Read the coefficients into prm_ (FatalIOError when out of range)
        void readCoeffs(const dictionary& viscosityProperties);

        //- The registered static pressure, checked (FatalError otherwise);
        //  nullptr only while the mixture is constructed (pitfall 1)
        const volScalarField* pressure() const;

        //- Report once how many cells have p below pMin (pitfall 3)
        void reportPressureFloor(const volScalarField& p);

        //- nu from the kernel in every cell (its vector loop) and on the
        //  faces of non-constraint patches, for the given D and p
        void calcNu(const volSymmTensorField& D, const volScalarField& p);

        //- Keep the D and p used, as D_<name> and p_<name> (writeInputs)
        void storeInputs(const volSymmTensorField& D, const volScalarField& p);


public:

    // Constructors

        granularViscosity
        (
            const word& modelType,
            granvisc::rheology::Surface surface,
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    virtual ~granularViscosity() = default;


    // Member Functions

        //- The kernel parameters in use
        const granvisc::rheology::ViscosityParams& params() const
        {
            return prm_;
        }

        virtual tmp<volScalarField> nu() const
        {
            return nu_;
        }

        virtual tmp<scalarField> nu(const label patchi) const
        {
            return nu_.boundaryField()[patchi];
        }

        //- Update nu from the current U and p (calcNu)
        virtual void correct();

        virtual bool read(const dictionary& viscosityProperties);
};


} // End namespace viscosityModels
} // End namespace Foam

#endif
