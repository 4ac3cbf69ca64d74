#include "loadModel.H"
#include "dictionaryChecks.H"

namespace Foam
{
namespace ekijoka
{
    defineTypeNameAndDebug(loadModel, 0);
    defineRunTimeSelectionTable(loadModel, dictionary);
}
}


Foam::ekijoka::loadModel::loadModel
(
    const dictionary& dict,
    const fileName& dictFile,
    const particleStencils& stencils,
    const solidFraction& solid,
    const directForcing& forcing
)
:
    virtualMass_(readOptional<scalar>(dict, "virtualMass", 0.0, dictFile)),
    referenceDensity_(0),
    impulseTime_(0),
    stencils_(stencils),
    solid_(solid),
    forcing_(forcing),
    sumShares_
    (
        [](scalarField& values)
        {
            Pstream::listCombineGather(values, plusEqOp<scalar>());
            Pstream::listCombineScatter(values);
        }
    )
{
    if (virtualMass_ > 0)
    {
        referenceDensity_ = readRequired<scalar>
        (
            dict, "referenceDensity", dictFile, "referenceDensity 1000;"
        );
    }
}


Foam::vectorField Foam::ekijoka::loadModel::remap
(
    const vectorField& old,
    const labelList& from
)
{
    vectorField out(from.size(), Zero);
    forAll(from, i)
    {
        if (from[i] >= 0 && from[i] < old.size()) out[i] = old[from[i]];
    }
    return out;
}


void Foam::ekijoka::loadModel::start
(
    const volScalarField& rho,
    const volVectorField& U,
    const vector& g,
    const labelList& from,
    const boolList& fresh
)
{
    const label n = stencils_.cloud().size();
    // the set changes at a coupling step, just after addLoads: what is kept
    // is zero unless the state was read on a restart
    impulse_ = remap(impulse_, from);
    angImpulse_ = remap(angImpulse_, from);

    // The load is sent one coupling step late: the first DEM step would see
    // gravity alone (a neutral particle sank at 0.4 g for that step and
    // kept the speed)
    const scalarField& V = stencils_.mesh().V();
    const volScalarField& phiS = solid_.phiS();
    startForce_.setSize(n);
    startForce_ = Zero;
    for (const label c : stencils_.cells())
    {
        startForce_[stencils_.nearest(c)] -= phiS[c]*rho[c]*V[c]*g;
    }
    startModel(rho, U, from, fresh);
}


void Foam::ekijoka::loadModel::computeLoads
(
    const volScalarField& rho,
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField& mu,
    const vector& g
)
{
    const scalar dt = stencils_.mesh().time().deltaTValue();
    const label n = stencils_.cloud().size();
    vectorField F(n, Zero), T(n, Zero);
    stepLoad(rho, U, p, mu, g, F, T);
    impulse_ += F*dt;
    angImpulse_ += T*dt;
    impulseTime_ += dt;
}


void Foam::ekijoka::loadModel::addLoads(particleCloud& cloud)
{
    if (impulseTime_ > 0)
    {
        addScaled(cloud, impulse_/impulseTime_, angImpulse_/impulseTime_);
    }
    else if (startForce_.size() == cloud.size())
    {
        // no step computed yet: the first DEM step gets the buoyancy
        addScaled(cloud, startForce_, vectorField(cloud.size(), Zero));
    }
    startForce_.clear();
    impulse_ = Zero;
    angImpulse_ = Zero;
    impulseTime_ = 0;
}


void Foam::ekijoka::loadModel::addScaled
(
    particleCloud& cloud,
    const vectorField& F,
    const vectorField& T
) const
{
    const label emptyDir = stencils_.emptyDir();
    if (emptyDir < 0)
    {
        cloud.force += F;
        cloud.torque += T;
        return;
    }
    // 2D: the flow acts on a disk of the mesh's thickness t, LIGGGHTS moves
    // a sphere. Scale the load by the mass ratio so that both accelerate
    // alike: F_sphere = F_disk m_s/m_d with m_s/m_d = 4R/(3t), and
    // T_sphere = T_disk I_s/I_d = 0.8 (m_s/m_d) T_disk (I_s = 2/5 m_s R^2,
    // I_d = 1/2 m_d R^2). Gravity and contacts act on the sphere as usual.
    // Only the in-plane force and the spin about the normal exist in 2D: the
    // rest is round-off of the plane's sums (or a disk that LIGGGHTS let
    // drift out of the plane), set to zero so it cannot grow.
    const scalar t = stencils_.mesh().bounds().span()[emptyDir];
    forAll(cloud.id, i)
    {
        const scalar c2 = sqr(stencils_.radiusRatio());
        const scalar ratio = 4*cloud.radius[i]/(3*t*c2);
        vector f(ratio*F[i]);
        f[emptyDir] = 0;
        vector m(Zero);
        m[emptyDir] = 0.8*ratio*T[i][emptyDir]/c2;
        cloud.force[i] += f;
        cloud.torque[i] += m;
    }
}


void Foam::ekijoka::loadModel::saveState(carriedLoadState& s) const
{
    s.impulse = impulse_;
    s.angularImpulse = angImpulse_;
    s.impulseTime = impulseTime_;
}


void Foam::ekijoka::loadModel::readState(const dictionary& d)
{
    impulse_ = d.get<vectorField>("impulse");
    angImpulse_ = d.get<vectorField>("angularImpulse");
    impulseTime_ = d.get<scalar>("impulseTime");
}


void Foam::ekijoka::carriedLoadState::write(Ostream& os) const
{
    os.beginBlock("immersedBoundary");
    os.writeEntry("ids", ids);
    os.writeEntry("impulse", impulse);
    os.writeEntry("angularImpulse", angularImpulse);
    os.writeEntry("impulseTime", impulseTime);
    os.writeEntry("momentum", momentum);
    os.writeEntry("angularMomentum", angularMomentum);
    os.endBlock();
}
