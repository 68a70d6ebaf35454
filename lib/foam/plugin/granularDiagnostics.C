/*---------------------------------------------------------------------------*\
  granvisc OpenFOAM plug-in: the paper's diagnostics as a function object.
  See granularDiagnostics.H for the quantities and the dictionary.  All
  rheology is granvisc::rheology (yield_viscosity, kinematic_viscosity,
  deviatoric_invariants), never re-implemented.
\*---------------------------------------------------------------------------*/

#include "granularDiagnostics.H"
#include "granularViscosity.H"
#include "granvisc/rheology/constants.hpp"
#include "addToRunTimeSelectionTable.H"
#include "fvc.H"
#include "fvcGrad.H"
#include "IOdictionary.H"
#include "surfaceFields.H"
#include "OSspecific.H"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(granularDiagnostics, 0);
    addToRunTimeSelectionTable(functionObject, granularDiagnostics, dictionary);
}
}

namespace
{

const double degPerRad = 180.0/granvisc::rheology::pi;

// The bin of theta [rad] among nBins equal bins over [-30, 30] deg
inline int lodeBin(double theta, int nBins)
{
    int b = static_cast<int>(std::floor((theta*degPerRad + 30.0)/60.0*nBins));
    return b < 0 ? 0 : (b > nBins - 1 ? nBins - 1 : b);
}

struct Stats
{
    double max = 0, p99 = 0;
    long n = 0;
};

// max and the value at rank ceil(0.99 n) of the sorted values
Stats statsOf(std::vector<double> v)
{
    Stats s;
    s.n = static_cast<long>(v.size());
    if (v.empty())
    {
        return s;
    }
    std::sort(v.begin(), v.end());
    s.max = v.back();
    std::size_t k =
        static_cast<std::size_t>(std::ceil(0.99*static_cast<double>(v.size())));
    k = k == 0 ? 0 : k - 1;
    s.p99 = v[std::min(k, v.size() - 1)];
    return s;
}

// All processors' values on the master (the others get an empty list)
std::vector<double> gatherAll(const std::vector<double>& local)
{
    Foam::List<Foam::scalarList> all(Foam::Pstream::nProcs());
    Foam::scalarList& mine = all[Foam::Pstream::myProcNo()];
    mine.setSize(static_cast<Foam::label>(local.size()));
    forAll(mine, i)
    {
        mine[i] = local[i];
    }
    Foam::Pstream::gatherList(all);
    std::vector<double> out;
    if (Foam::Pstream::master())
    {
        forAll(all, proci)
        {
            out.insert(out.end(), all[proci].begin(), all[proci].end());
        }
    }
    return out;
}

std::string num(double v)
{
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::granularDiagnostics::granularDiagnostics
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    phaseName_("sand"),
    alphaName_("alpha.sand"),
    UName_("U"),
    pName_("p"),
    sandFraction_(0.5),
    shearBandRate_(1),
    shearBandLode_(5/degPerRad),
    prm_(),
    energy_(nBins, Zero),
    lastIndex_(-1)
{
    read(dict);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::dictionary
Foam::functionObjects::granularDiagnostics::phaseDict() const
{
    const IOdictionary tp
    (
        IOobject
        (
            "transportProperties",
            time_.constant(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    if (tp.isDict(phaseName_))
    {
        return tp.subDict(phaseName_);       // interFoam: sand { ... }
    }
    if (tp.found("phases"))
    {
        // multiphaseInterFoam: phases ( sand { ... } air { ... } );
        const PtrList<entry> phases(tp.lookup("phases"));
        forAll(phases, i)
        {
            if (phases[i].keyword() == phaseName_ && phases[i].isDict())
            {
                return phases[i].dict();
            }
        }
    }
    FatalIOErrorInFunction(tp)
        << type() << " " << name() << ": phase '" << phaseName_
        << "' not found in constant/transportProperties: expected a"
        << " dictionary '" << phaseName_ << "' or an entry of 'phases'"
        << exit(FatalIOError);
    return dictionary();
}


void Foam::functionObjects::granularDiagnostics::readModel()
{
    const dictionary pd(phaseDict());
    const word model(pd.get<word>("transportModel"));
    const volVectorField& U = lookupObject<volVectorField>(UName_);
    const surfaceScalarField& phi = lookupObject<surfaceScalarField>("phi");
    // The model's own constructor reads and validates the coefficients; it
    // lives only here (its nu field is deregistered with it)
    autoPtr<viscosityModel> m
    (
        viscosityModel::New(name() + ":" + phaseName_, pd, U, phi)
    );
    const viscosityModels::granularViscosity* g =
        dynamic_cast<const viscosityModels::granularViscosity*>(&m());
    if (!g)
    {
        FatalErrorInFunction
            << type() << " " << name() << ": phase '" << phaseName_
            << "' has transportModel " << model << ": expected"
            << " granularDruckerPrager, granularMohrCoulomb or"
            << " granularMatsuokaNakai (granvisc's plug-in)"
            << exit(FatalError);
    }
    prm_ = g->params();
}


Foam::tmp<Foam::volSymmTensorField>
Foam::functionObjects::granularDiagnostics::strainRate() const
{
    return symm(fvc::grad(lookupObject<volVectorField>(UName_)));
}


// * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * //

bool Foam::functionObjects::granularDiagnostics::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    phaseName_ = dict.getOrDefault<word>("phase", "sand");
    alphaName_ = dict.getOrDefault<word>("alpha", "alpha." + phaseName_);
    UName_ = dict.getOrDefault<word>("U", "U");
    sandFraction_ = dict.getOrDefault<scalar>("sandFraction", 0.5);
    shearBandRate_ = dict.getOrDefault<scalar>("shearBandRate", 1.0);
    const scalar lodeDeg = dict.getOrDefault<scalar>("shearBandLode", 5.0);
    if (!(sandFraction_ > 0 && sandFraction_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << name() << ": sandFraction = " << sandFraction_
            << ": expected in (0, 1)" << exit(FatalIOError);
    }
    if (!(shearBandRate_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << name() << ": shearBandRate = " << shearBandRate_
            << " 1/s: expected > 0 1/s" << exit(FatalIOError);
    }
    if (!(lodeDeg > 0 && lodeDeg < 30))
    {
        FatalIOErrorInFunction(dict)
            << name() << ": shearBandLode = " << lodeDeg
            << " deg: expected in (0, 30) deg" << exit(FatalIOError);
    }
    shearBandLode_ = lodeDeg/degPerRad;

    readModel();
    const dictionary pd(phaseDict());
    const word model(pd.get<word>("transportModel"));
    pName_ = dict.getOrDefault<word>
    (
        "p", pd.optionalSubDict(model + "Coeffs").getOrDefault<word>("pName", "p")
    );
    Info<< type() << " " << name() << ": phase " << phaseName_ << " ("
        << model << ", rho " << prm_.rho << " kg/m^3), " << alphaName_
        << ", " << UName_ << ", " << pName_ << "; shear bands: ||D|| > "
        << shearBandRate_ << " 1/s, |theta| < " << lodeDeg << " deg" << nl;
    return true;
}


bool Foam::functionObjects::granularDiagnostics::execute()
{
    if (time_.timeIndex() == lastIndex_)
    {
        return true;
    }
    lastIndex_ = time_.timeIndex();

    const scalar dt = time_.deltaTValue();
    const volSymmTensorField D(strainRate());
    const volScalarField& p = lookupObject<volScalarField>(pName_);
    const volScalarField& alpha = lookupObject<volScalarField>(alphaName_);
    const scalarField& V = mesh_.V();
    const granvisc::rheology::ViscosityModel model(prm_);

    forAll(V, celli)
    {
        const scalar a = alpha[celli];
        if (!(a > 0))
        {
            continue;
        }
        const granvisc::rheology::Sym3 d = Foam::toGranvisc(D[celli]);
        const granvisc::rheology::DeviatoricInvariants inv =
            granvisc::rheology::deviatoric_invariants(d);
        if (inv.at_rest)
        {
            continue;
        }
        const double eta = prm_.rho*model.kinematic_viscosity(d, p[celli]);
        const double power = 4.0*a*eta*inv.norm*inv.norm;       // [W/m^3]
        energy_[lodeBin(inv.theta, nBins)] += power*V[celli]*dt;
    }
    return true;
}


bool Foam::functionObjects::granularDiagnostics::write()
{
    namespace rh = granvisc::rheology;

    const volSymmTensorField D(strainRate());
    const volScalarField& p = lookupObject<volScalarField>(pName_);
    const volScalarField& alpha = lookupObject<volScalarField>(alphaName_);
    const scalarField& V = mesh_.V();

    rh::ViscosityParams dp = prm_, mc = prm_, mn = prm_;
    dp.surface = rh::Surface::drucker_prager;
    mc.surface = rh::Surface::mohr_coulomb;
    mn.surface = rh::Surface::matsuoka_nakai;
    const rh::ViscosityModel dpModel(dp), mcModel(mc), mnModel(mn);

    auto field = [&](const word& fieldName)
    {
        return new volScalarField
        (
            IOobject
            (
                fieldName,
                time_.timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedScalar(dimless, Zero)
        );
    };
    autoPtr<volScalarField> lode(field("lodeAngle"));
    autoPtr<volScalarField> rMC(field("stressRatioMC"));
    autoPtr<volScalarField> rMN(field("stressRatioMN"));

    std::vector<double> ratiosMC, ratiosMN;
    scalar bandVolume = 0, fastVolume = 0;
    forAll(V, celli)
    {
        const rh::Sym3 d = Foam::toGranvisc(D[celli]);
        const rh::DeviatoricInvariants inv = rh::deviatoric_invariants(d);
        lode->primitiveFieldRef()[celli] = inv.theta*degPerRad;
        if (alpha[celli] < sandFraction_)
        {
            continue;
        }
        if (inv.norm > shearBandRate_)
        {
            fastVolume += V[celli];
            if (std::fabs(inv.theta) < shearBandLode_)
            {
                bandVolume += V[celli];
            }
        }
        const rh::YieldViscosity ydp = dpModel.yield_viscosity(d, p[celli]);
        if (ydp.at_rest || !(ydp.eta > 0))
        {
            continue;
        }
        const double a = mcModel.yield_viscosity(d, p[celli]).eta/ydp.eta;
        const double b = mnModel.yield_viscosity(d, p[celli]).eta/ydp.eta;
        rMC->primitiveFieldRef()[celli] = a;
        rMN->primitiveFieldRef()[celli] = b;
        ratiosMC.push_back(a);
        ratiosMN.push_back(b);
    }
    for (volScalarField* f : {lode.get(), rMC.get(), rMN.get()})
    {
        f->correctBoundaryConditions();
        f->write();
    }

    // Reductions over all processors
    reduce(bandVolume, sumOp<scalar>());
    reduce(fastVolume, sumOp<scalar>());
    List<scalar> energy(energy_);
    forAll(energy, b)
    {
        reduce(energy[b], sumOp<scalar>());
    }
    const Stats sMC = statsOf(gatherAll(ratiosMC));
    const Stats sMN = statsOf(gatherAll(ratiosMN));

    if (!Pstream::master())
    {
        return true;
    }
    scalar total = 0;
    forAll(energy, b)
    {
        total += energy[b];
    }
    // |theta| < 5 deg: the two middle bins
    const scalar middle = energy[nBins/2 - 1] + energy[nBins/2];
    const scalar fraction5 = total > 0 ? middle/total : 0;

    const fileName dir =
        time_.globalPath()/"postProcessing"/name()/time_.timeName();
    mkDir(dir);
    {
        std::ofstream os((dir/"dissipation.dat").c_str());
        os << "# " << name() << " at t = " << time_.timeName()
           << " s: energy dissipated in the sand since the start of the run,"
           << " by the Lode angle of D\n"
           << "# thetaMin_deg thetaMax_deg energy_J fraction\n";
        for (label b = 0; b < nBins; ++b)
        {
            os << num(-30.0 + 60.0*b/nBins) << ' '
               << num(-30.0 + 60.0*(b + 1)/nBins) << ' ' << num(energy[b])
               << ' ' << num(total > 0 ? energy[b]/total : 0) << '\n';
        }
    }
    {
        std::ofstream os((dir/"summary.dat").c_str());
        os << "# " << name() << " at t = " << time_.timeName()
           << " s (volumes of this mesh; ||D|| = sqrt(tr(dev(D)^2)/2))\n"
           << "# quantity value\n"
           << "time " << num(time_.value()) << '\n'
           << "energy_J " << num(total) << '\n'
           << "energy_fraction_lode_5deg " << num(fraction5) << '\n'
           << "shear_band_volume_m3 " << num(bandVolume) << '\n'
           << "fast_sand_volume_m3 " << num(fastVolume) << '\n'
           << "stress_ratio_cells " << sMC.n << '\n'
           << "stress_ratio_mc_dp_max " << num(sMC.max) << '\n'
           << "stress_ratio_mc_dp_p99 " << num(sMC.p99) << '\n'
           << "stress_ratio_mn_dp_max " << num(sMN.max) << '\n'
           << "stress_ratio_mn_dp_p99 " << num(sMN.p99) << '\n';
    }
    Info<< type() << " " << name() << ": t = " << time_.timeName()
        << " s: energy " << total << " J (" << 100*fraction5
        << "% at |theta| < 5 deg), shear bands " << bandVolume
        << " m^3, MC/DP max " << sMC.max << ", MN/DP max " << sMN.max
        << nl;
    return true;
}
