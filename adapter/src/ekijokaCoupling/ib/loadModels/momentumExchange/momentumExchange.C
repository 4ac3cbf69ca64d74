#include "momentumExchange.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "inputError.H"

namespace Foam
{
namespace ekijoka
{
namespace loadModels
{
    defineTypeNameAndDebug(momentumExchange, 0);
    addToRunTimeSelectionTable(loadModel, momentumExchange, dictionary);
}
}
}


Foam::ekijoka::loadModels::momentumExchange::momentumExchange
(
    const dictionary& dict,
    const fileName& dictFile,
    const particleStencils& stencils,
    const solidFraction& solid,
    const directForcing& forcing
)
:
    loadModel(dict, dictFile, stencils, solid, forcing)
{}


void Foam::ekijoka::loadModels::momentumExchange::innerMomentum
(
    const volScalarField& rho,
    const volVectorField& U,
    vectorField& P,
    vectorField& L
) const
{
    const particleCloud& cloud = stencils_.cloud();
    P.setSize(cloud.size());
    L.setSize(cloud.size());
    P = Zero;
    L = Zero;
    const scalarField& V = stencils_.mesh().V();
    for (const label c : stencils_.cells())
    {
        const label p = stencils_.nearest(c);
        const vector m = solid_.innerDensity(c, rho)*U[c]*V[c];
        P[p] += m;
        L[p] += stencils_.arm(c) ^ m;
    }
}


void Foam::ekijoka::loadModels::momentumExchange::startModel
(
    const volScalarField& rho,
    const volVectorField& U,
    const labelList& from,
    const boolList& fresh
)
{
    // a particle new to the run starts from the momentum of its fluid; one
    // kept keeps the momentum of its last step (a particle new to this rank
    // had no cells here: zero)
    vectorField P, L;
    innerMomentum(rho, U, P, L);
    momentum0_ = remap(momentum0_, from);
    angMomentum0_ = remap(angMomentum0_, from);
    forAll(fresh, i)
    {
        if (fresh[i])
        {
            momentum0_[i] = P[i];
            angMomentum0_[i] = L[i];
        }
    }
}


void Foam::ekijoka::loadModels::momentumExchange::stepLoad
(
    const volScalarField& rho,
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField& mu,
    const vector& g,
    vectorField& F,
    vectorField& T
)
{
    const scalar dt = stencils_.mesh().time().deltaTValue();
    const scalarField& V = stencils_.mesh().V();
    const volVectorField& f = forcing_.f();
    const volScalarField& phiS = solid_.phiS();
    const DynamicList<label>& cells = stencils_.cells();

    vectorField P, L;
    innerMomentum(rho, U, P, L);
    // The buoyancy -sum(phiS rho V) g, scaled per particle by V_p/sum(phiS V):
    // a cell takes the ramp of its nearest particle only, so where the ramps
    // of touching particles overlap sum(phiS V) falls short of V_p (0.86 V_p
    // in a packed 3D bed at d/h 4: upwardSeepage). Alone, the ratio is 1.
    const particleCloud& cloud = stencils_.cloud();
    vectorField buoyancy(cloud.size(), Zero);
    scalarField solidVolume(cloud.size(), 0.0);
    forAll(cells, i)
    {
        const label c = cells[i];
        const label k = stencils_.nearest(c);
        const vector r = stencils_.arm(c);
        // with solidMixture the pressure step accelerates a mixture of
        // density rhoP = mixRatio rho: the forcing acts on it as mixRatio f
        const scalar ratio = solid_.mixRatio(i);
        const vector fb = -phiS[c]*rho[c]*V[c]*g;
        const vector fc = -ratio*f[c]*V[c];
        F[k] += fc;
        // no torque from the buoyancy: pressure on a sphere points through its
        // centre, so any hydrostatic field has none about it. The cells' sum
        // r x fb is not zero where touching or overlapping particles share the
        // ramp (a cell goes to its nearest particle only), a torque that no
        // pressure field gives
        T[k] += r ^ fc;
        buoyancy[k] += fb;
        solidVolume[k] += phiS[c]*V[c];
    }
    // a particle's cells may be on several ranks: sum(phiS V) over all
    // (exchange local: the cloud differs from rank to rank, by particle)
    sumShares_(solidVolume);
    const label emptyDir = stencils_.emptyDir();
    const scalar t =
        emptyDir < 0 ? 0 : stencils_.mesh().bounds().span()[emptyDir];
    forAll(F, k)
    {
        const scalar Rf = stencils_.fluidRadius(k);
        const scalar Vp = emptyDir < 0
            ? 4.0/3.0*constant::mathematical::pi*pow3(Rf)
            : constant::mathematical::pi*sqr(Rf)*t;
        F[k] += solidVolume[k] > 0 ? buoyancy[k]*Vp/solidVolume[k] : buoyancy[k];
    }
    F += (P - momentum0_)/dt;
    T += (L - angMomentum0_)/dt;
    momentum0_ = P;
    angMomentum0_ = L;
}


void Foam::ekijoka::loadModels::momentumExchange::saveState
(
    carriedLoadState& s
) const
{
    loadModel::saveState(s);
    s.momentum = momentum0_;
    s.angularMomentum = angMomentum0_;
}


void Foam::ekijoka::loadModels::momentumExchange::readState(const dictionary& d)
{
    loadModel::readState(d);
    momentum0_ = d.get<vectorField>("momentum");
    angMomentum0_ = d.get<vectorField>("angularMomentum");
    if (momentum0_.size() != d.get<labelList>("ids").size())
    {
        // surfaceTraction carries no inner momentum
        inputError
        (
            d.topDict().name(), "immersedBoundary.momentum",
            "has no inner momentum for the particles (the state was written "
            "with another force method)",
            "restart with the force of the run that wrote it, or start anew"
        );
    }
}
