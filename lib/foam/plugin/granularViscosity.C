/*---------------------------------------------------------------------------*\
  granvisc OpenFOAM plug-in: the shared base of the granular viscosity models.
  See granularViscosity.H for the equations, the coefficients and the handling
  of the pressure.  All rheology is granvisc::rheology::kinematic_viscosity,
  for the cells and boundary faces through its vector loop, ViscosityBatch.
\*---------------------------------------------------------------------------*/

#include "granularViscosity.H"
#include "fvc.H"
#include "fvcGrad.H"

#include <stdexcept>
#include <string>
#include <vector>


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::granularViscosity::granularViscosity
(
    const word& modelType,
    granvisc::rheology::Surface surface,
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    viscosityModel(name, viscosityProperties, U, phi),
    modelType_(modelType),
    surface_(surface),
    coeffs_(),
    prm_(),
    pName_("p"),
    writeInputs_(false),
    corrected_(false),
    nu_
    (
        IOobject
        (
            name,
            U_.time().timeName(),
            U_.db(),
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        U_.mesh(),
        dimensionedScalar(dimViscosity, Zero)
    )
{
    readCoeffs(viscosityProperties);

    // Pitfall 1: p is not registered yet.  nuMax is the kernel's value at
    // rest (D = 0); it is replaced by the first correct().
    nu_ = dimensionedScalar("nuMax", dimViscosity, prm_.nu_max);

    Info<< "    " << modelType_ << " (granvisc kernel, surface "
        << granvisc::rheology::long_name(surface_) << "): ";
    const granvisc::rheology::FrictionParams& f = prm_.friction;
    if (f.law == granvisc::rheology::FrictionLaw::constant)
    {
        Info<< "friction constant, phi "
            << f.phi*180.0/constant::mathematical::pi << " deg (mu = sin(phi))";
    }
    else
    {
        if (f.law == granvisc::rheology::FrictionLaw::mu_i)
        {
            Info<< "friction muI (mu2 " << f.mu_2;
        }
        else
        {
            Info<< "friction muIRegularised (muD " << f.mu_d << ", muInf "
                << f.mu_inf << ", alphaReg " << f.alpha_reg << ", I1N "
                << f.i_1n;
        }
        Info<< ", muS " << f.mu_s << ", I0 " << f.i_0 << ", d "
            << f.grain_diameter << " m, rhoS " << f.rho_s
            << " kg/m^3; phi unused)";
    }
    Info<< ", rho " << prm_.rho << " kg/m^3, nu in [" << prm_.nu_min
        << ", " << prm_.nu_max << "] m^2/s, pMin " << prm_.p_min
        << " Pa, strainRateFloor " << prm_.strain_rate_floor
        << " 1/s, pressure field " << pName_ << nl;
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

namespace
{

//- The value (as typed: phi in degrees) of a parameter's entry in the
//  coefficients, with the dimensions of its unit; an optional entry that is
//  not given is the parameter's default
Foam::scalar readEntry
(
    const Foam::dictionary& coeffs,
    const granvisc::rheology::Parameter& p,
    const granvisc::foam::CoeffEntry& e
)
{
    using namespace Foam;
    int d[7];
    if (!granvisc::foam::dimensionsOf(p.unit, d))
    {
        FatalErrorInFunction
            << "material parameter " << p.name.c_str()
            << ": no OpenFOAM dimensions for its unit '" << p.unit.c_str()
            << "'" << exit(FatalError);
    }
    const word name(e.entry);
    const bool optional = e.read == granvisc::foam::CoeffRead::optional;
    const scalar byDefault = p.default_value.number;
    if (granvisc::foam::dimensionless(d))
    {
        return optional
          ? coeffs.getOrDefault<scalar>(name, byDefault)
          : coeffs.get<scalar>(name);
    }
    const dimensionSet dims(d[0], d[1], d[2], d[3], d[4], d[5], d[6]);
    return optional
      ? dimensionedScalar::getOrDefault(name, coeffs, dims, byDefault).value()
      : dimensionedScalar(name, dims, coeffs).value();
}

//- Set the parameter's field from its entry
void readInto
(
    const Foam::dictionary& coeffs,
    const granvisc::rheology::Parameter& p,
    const granvisc::foam::CoeffEntry& e
)
{
    granvisc::rheology::ParamValue v;
    v.number = readEntry(coeffs, p, e);
    p.set(v);
}

} // End anonymous namespace


void Foam::viscosityModels::granularViscosity::readCoeffs
(
    const dictionary& viscosityProperties
)
{
    coeffs_ = viscosityProperties.optionalSubDict(modelType_ + "Coeffs");

    // The entries every friction law reads, then (below, after the friction
    // keyword) the law's own: both in the case writer's order
    // (granularCoeffs.H), each set into the field its parameter is bound to
    // (granvisc/rheology/material.hpp)
    namespace rh = granvisc::rheology;
    namespace gf = granvisc::foam;
    rh::ViscosityParams prm;
    prm.surface = surface_;
    const std::vector<rh::Parameter> rows = rh::material_parameters(prm);
    for (const gf::CoeffEntry& e : gf::sandCoeffs)
    {
        if (e.read != gf::CoeffRead::byLaw)
        {
            readInto(coeffs_, *rh::find_parameter(rows, e.parameter), e);
        }
    }
    pName_ = coeffs_.getOrDefault<word>("pName", "p");
    writeInputs_ = coeffs_.getOrDefault<bool>("writeInputs", false);

    // nu = eta/rho must use the density the mixture uses for this phase
    if (viscosityProperties.found("rho"))
    {
        const dimensionedScalar rhoPhase
        (
            "rho", dimDensity, viscosityProperties
        );
        if (mag(rhoPhase.value() - prm.rho) > 1e-12*prm.rho)
        {
            FatalIOErrorInFunction(coeffs_)
                << modelType_ << "Coeffs: rho = " << prm.rho
                << " kg/m^3 differs from the phase's rho = "
                << rhoPhase.value() << " kg/m^3: expected the same density"
                << exit(FatalIOError);
        }
    }

    const word friction = coeffs_.getOrDefault<word>("friction", "constant");
    bool knownFriction = false;
    for (const granvisc::rheology::FrictionLawInfo& e
         : granvisc::rheology::friction_law_registry)
    {
        if (friction == e.openfoam_name)
        {
            prm.friction.law = e.law;
            knownFriction = true;
        }
    }
    if (!knownFriction)
    {
        std::vector<std::string> known;
        for (const granvisc::rheology::FrictionLawInfo& e
             : granvisc::rheology::friction_law_registry)
        {
            known.push_back(e.openfoam_name);
        }
        FatalIOErrorInFunction(coeffs_)
            << modelType_ << "Coeffs: friction: "
            << granvisc::rheology::unknown_name_message
               (
                   "friction law", friction, known
               ).c_str()
            << exit(FatalIOError);
    }
    // mu2 of mu(I) (Jop, Forterre & Pouliquen 2006); muD, muInf, alphaReg and
    // I1N of the regularised mu(I) (Barker & Gray 2017: the mu_inf law above
    // I1N, sqrt(alpha/ln(A/I)) below it; I1N as written by granvisc, the
    // lower root of C(I)); muS, I0, d and rhoS of both, I = 2||D|| d/sqrt(p/rhoS)
    for (const gf::CoeffEntry& e : gf::sandCoeffs)
    {
        const rh::Parameter& p = *rh::find_parameter(rows, e.parameter);
        if (e.read == gf::CoeffRead::byLaw && gf::reads(e, p, prm.friction.law))
        {
            readInto(coeffs_, p, e);
        }
    }
    if (surface_ == granvisc::rheology::Surface::matsuoka_nakai)
    {
        const word cal = coeffs_.getOrDefault<word>
        (
            "calibration",
            granvisc::rheology::to_string(prm.mn_calibration)
        );
        try
        {
            prm.mn_calibration =
                granvisc::rheology::mn_calibration_from_name(cal);
        }
        catch (const std::invalid_argument& e)
        {
            FatalIOErrorInFunction(coeffs_)
                << modelType_ << "Coeffs: calibration: " << e.what()
                << exit(FatalIOError);
        }
    }

    try
    {
        granvisc::rheology::validate(prm);
    }
    catch (const std::invalid_argument& e)
    {
        FatalIOErrorInFunction(coeffs_)
            << modelType_ << "Coeffs: " << e.what() << exit(FatalIOError);
    }
    prm_ = prm;
}


const Foam::volScalarField*
Foam::viscosityModels::granularViscosity::pressure() const
{
    const objectRegistry& db = U_.db();
    const Time& runTime = U_.time();
    if (!db.foundObject<volScalarField>(pName_))
    {
        // Pitfall 1: the mixture calls correct() from its own constructor,
        // before the solver has created p.  Only then is a missing p
        // expected; the caller keeps nu = nuMax (the value at rest) until the
        // first correct() of the time loop, which precedes the first momentum
        // equation.  Any later absence is an error, never a silent zero.
        if (runTime.timeIndex() == runTime.startTimeIndex())
        {
            return nullptr;
        }
        FatalErrorInFunction
            << modelType_ << ": no pressure field '" << pName_
            << "' registered at time " << runTime.timeName()
            << ". Expected the static pressure [Pa] of interFoam or"
            << " multiphaseInterFoam; registered volScalarFields: "
            << db.sortedNames<volScalarField>() << exit(FatalError);
    }
    const volScalarField& p = db.lookupObject<volScalarField>(pName_);
    if (p.dimensions() != dimPressure)
    {
        FatalErrorInFunction
            << modelType_ << ": pressure field '" << pName_
            << "' has dimensions " << p.dimensions()
            << ", expected " << dimPressure << " (static pressure in Pa;"
            << " a kinematic pressure p/rho cannot be used)"
            << exit(FatalError);
    }
    return &p;
}


void Foam::viscosityModels::granularViscosity::reportPressureFloor
(
    const volScalarField& p
)
{
    // Pitfall 3, made visible once: p below the floor (e.g. p = rho*gh < 0
    // before the first pressure solve when hRef = 0)
    if (corrected_)
    {
        return;
    }
    label nFloored = 0;
    forAll(p, celli)
    {
        if (p[celli] < prm_.p_min)
        {
            ++nFloored;
        }
    }
    reduce(nFloored, sumOp<label>());
    Info<< "    " << modelType_ << ": first evaluation at time "
        << U_.time().timeName() << ": " << nFloored
        << " cells with " << pName_ << " < pMin = " << prm_.p_min
        << " Pa (floored to pMin; min " << pName_ << " = "
        << gMin(p.primitiveField()) << " Pa)" << nl;
    corrected_ = true;
}


void Foam::viscosityModels::granularViscosity::calcNu
(
    const volSymmTensorField& D,
    const volScalarField& p
)
{
    // One model per update: sin(phi) and the MN cubic once, not per cell
    const granvisc::rheology::ViscosityModel model(prm_);

    // Cells and boundary faces: the kernel's vector loop (batch.hpp: the same
    // values as model.kinematic_viscosity, several cells per instruction,
    // every friction law) on the strain rates in granvisc's component order
    const granvisc::rheology::ViscosityBatch batch(model);
    std::vector<granvisc::rheology::Sym3> Dg;
    auto evaluate = [&]
    (
        const symmTensorField& Df,
        const scalarField& pf,
        scalarField& nuf
    )
    {
        Dg.resize(Df.size());
        forAll(Df, i)
        {
            Dg[i] = toGranvisc(Df[i]);
        }
        batch(Dg.data(), pf.cdata(), nuf.data(), Dg.size());
    };
    evaluate(D.primitiveField(), p.primitiveField(), nu_.primitiveFieldRef());

    // Boundary faces of non-constraint patches, from the boundary values of
    // D and p; constraint (wedge, empty, symmetry) and coupled (processor)
    // patches are then evaluated by their own rules
    volScalarField::Boundary& nuB = nu_.boundaryFieldRef();
    forAll(nuB, patchi)
    {
        if (nuB[patchi].coupled() || nuB[patchi].type() != "calculated")
        {
            continue;
        }
        evaluate
        (
            D.boundaryField()[patchi],
            p.boundaryField()[patchi],
            nuB[patchi]
        );
    }
    nu_.correctBoundaryConditions();
}


void Foam::viscosityModels::granularViscosity::storeInputs
(
    const volSymmTensorField& D,
    const volScalarField& p
)
{
    if (!Dused_.valid())
    {
        Dused_.reset
        (
            new volSymmTensorField
            (
                IOobject
                (
                    "D_" + name_,
                    U_.time().timeName(),
                    U_.db(),
                    IOobject::NO_READ,
                    IOobject::AUTO_WRITE
                ),
                D
            )
        );
        pUsed_.reset
        (
            new volScalarField
            (
                IOobject
                (
                    "p_" + name_,
                    U_.time().timeName(),
                    U_.db(),
                    IOobject::NO_READ,
                    IOobject::AUTO_WRITE
                ),
                p
            )
        );
    }
    else
    {
        Dused_() == D;
        pUsed_() == p;
    }
}


// * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * //

void Foam::viscosityModels::granularViscosity::correct()
{
    const volScalarField* pPtr = pressure();
    if (!pPtr)
    {
        Info<< "    " << modelType_ << ": '" << pName_ << "' not registered"
            << " yet (mixture under construction): nu = nuMax = "
            << prm_.nu_max << " m^2/s until the first time step" << nl;
        return;
    }
    const volScalarField& p = *pPtr;
    const volSymmTensorField D(symm(fvc::grad(U_)));

    reportPressureFloor(p);
    calcNu(D, p);
    if (writeInputs_)
    {
        storeInputs(D, p);
    }
}


bool Foam::viscosityModels::granularViscosity::read
(
    const dictionary& viscosityProperties
)
{
    viscosityModel::read(viscosityProperties);
    readCoeffs(viscosityProperties);
    return true;
}
