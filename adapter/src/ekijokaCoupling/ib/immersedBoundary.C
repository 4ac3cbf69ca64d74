#include "immersedBoundary.H"
#include "dictionaryChecks.H"
#include "interpolationCellPoint.H"
#include "fvcGrad.H"
#include "cellLocator.H"
#include "stepTimes.H"



Foam::ekijoka::immersedBoundary::immersedBoundary
(
    const fvMesh& mesh,
    const particleCloud& cloud,
    const dictionary* dict,
    const fileName& dictFile
)
:
    mesh_(mesh),
    cloud_(cloud),
    active_(dict != nullptr),
    method_(forceMethod::momentumExchange),
    band_(0.25),
    probe_(1.0),
    width_(1),
    h_(0),
    virtualMass_(0),
    referenceDensity_(0),
    radiusRatio_(1),
    solidMixture_(false),
    solidViscosity_(-1),
    emptyDir_(-1),
    f_
    (
        IOobject
        (
            // read on a restart: the forcing of the last step starts the
            // first pressure corrector of the next one
            "fIb", mesh.time().timeName(), mesh,
            active_ ? IOobject::READ_IF_PRESENT : IOobject::NO_READ,
            active_ ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
        ),
        mesh, dimensionedVector(dimForce/dimVolume, Zero)
    ),
    phiS_
    (
        IOobject
        (
            "phiS", mesh.time().timeName(), mesh, IOobject::NO_READ,
            active_ ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
        ),
        mesh, dimensionedScalar(dimless, Zero)
    ),
    Utarget_
    (
        IOobject("Utarget", mesh.time().timeName(), mesh),
        mesh, dimensionedVector(dimVelocity, Zero)
    ),
    nearest_(active_ ? mesh.nCells() : 0, -1),
    dist_(active_ ? mesh.nCells() : 0, GREAT),
    nRequests_(0),
    impulseTime_(0),
    lastSlip_(0)
{
    if (!active_) return;

    const dictionary& d = *dict;
    checkKeys
    (
        d,
        {"force", "forcingBand", "probeDistance", "solidWidth", "virtualMass",
         "referenceDensity", "fluidRadiusRatio", "solidMixture", "solidViscosity"},
        dictFile
    );
    const word method = readOptional<word>(d, "force", "momentumExchange", dictFile);
    if (method == "surfaceTraction") method_ = forceMethod::surfaceTraction;
    else if (method != "momentumExchange")
    {
        inputError
        (
            dictFile, "immersedBoundary.force", "unknown force method '" + method + "'",
            "use one of: momentumExchange surfaceTraction"
        );
    }
    band_ = readOptional<scalar>(d, "forcingBand", 0.25, dictFile);
    probe_ = readOptional<scalar>(d, "probeDistance", 1.0, dictFile);
    solidMixture_ = readOptional<Switch>(d, "solidMixture", Switch(false), dictFile);
    width_ = readOptional<scalar>(d, "solidWidth", 1.0, dictFile);
    solidViscosity_ = readOptional<scalar>(d, "solidViscosity", -1.0, dictFile);
    if (d.found("solidViscosity") && (!solidMixture_ || solidViscosity_ < 0))
    {
        inputError
        (
            dictFile, "immersedBoundary.solidViscosity",
            solidMixture_ ? "must not be negative" : "is used only with solidMixture on",
            solidMixture_ ? "give mu_s in Pa s, e.g. solidViscosity 1e-3;"
                          : "add solidMixture on; or remove solidViscosity"
        );
    }
    virtualMass_ = readOptional<scalar>(d, "virtualMass", 0.0, dictFile);
    if (virtualMass_ > 0)
    {
        referenceDensity_ = readRequired<scalar>
        (
            d, "referenceDensity", dictFile, "referenceDensity 1000;"
        );
    }
    if (solidMixture_ && virtualMass_ <= 0)
    {
        // measured: the ten Cate E2 sphere at d/h 4 without it, its load
        // grew steadily to 3.4 times its weight and the run was stopped at 0.26 s
        inputError
        (
            dictFile, "immersedBoundary.solidMixture",
            "needs the virtual-mass stabilisation (without it the load of a "
            "moving particle drifts away)",
            "add virtualMass 1.5; referenceDensity <fluid density>;"
        );
    }
    radiusRatio_ = readOptional<scalar>(d, "fluidRadiusRatio", 1.0, dictFile);
    if (radiusRatio_ <= 0 || radiusRatio_ > 1)
    {
        inputError
        (
            dictFile, "immersedBoundary.fluidRadiusRatio",
            "must be in (0, 1], not " + Foam::name(radiusRatio_),
            "set fluidRadiusRatio 1; (0.8 keeps the pores of a 2D bed open)"
        );
    }
    if (probe_ <= band_)
    {
        inputError
        (
            dictFile, "immersedBoundary.probeDistance",
            "the probe (" + Foam::name(probe_) + " cells) must lie outside the "
            "forcing band (" + Foam::name(band_) + " cells)",
            "set probeDistance larger than forcingBand (defaults: 0.25 and 1)"
        );
    }

    // Cell size: one h for the whole mesh (the band, the probe distance and
    // phiS's ramp are in cells); in 2D the volume is an area times the
    // mesh's thickness. A graded mesh would give each of them another
    // meaning in every cell: refuse it.
    const scalar meanV = gSum(mesh.V())/returnReduce(mesh.nCells(), sumOp<label>());
    const scalar minV = gMin(mesh.V()), maxV = gMax(mesh.V());
    if (maxV > 1.01*minV)
    {
        inputError
        (
            "system/blockMeshDict", "simpleGrading",
            "the immersed boundary needs cells of one size, but the cell "
            "volumes range from " + Foam::name(minV) + " to " + Foam::name(maxV)
          + " m^3 (ratio " + Foam::name(maxV/minV) + ")",
            "mesh the region the particles move in uniformly (simpleGrading "
            "(1 1 1), equal cell counts per length in every block)"
        );
    }
    if (mesh.nGeometricD() == 2)
    {
        for (direction i = 0; i < 3; ++i)
        {
            if (mesh.geometricD()[i] < 0) emptyDir_ = i;
        }
        const boundBox& bb = mesh.bounds();
        h_ = Foam::sqrt(meanV/(bb.max()[emptyDir_] - bb.min()[emptyDir_]));
    }
    else
    {
        h_ = Foam::cbrt(meanV);
    }
    if (emptyDir_ < 0 && radiusRatio_ != 1)
    {
        inputError
        (
            dictFile, "immersedBoundary.fluidRadiusRatio",
            "is for 2D meshes only (this mesh is 3D, where the pores between "
            "touching spheres stay open)",
            "remove fluidRadiusRatio (or set it to 1)"
        );
    }

    Info<< "ekijoka: immersed boundary: force " << method
        << ", forcing band " << band_ << ", probe " << probe_
        << ", phiS width " << width_ << " cells (h = " << h_ << " m)"
        << ", virtual mass " << virtualMass_ << " x " << referenceDensity_
        << " kg/m^3"
        << (emptyDir_ >= 0 ? ", 2D: particles are disks of the mesh thickness" : "")
        << (radiusRatio_ != 1 ? ", fluid radius " + Foam::name(radiusRatio_) + " R" : "")
        << (solidMixture_ ? ", phiS in rho and mu (solidMixture)" : "")
        << endl;
    if (emptyDir_ >= 0 && radiusRatio_ == 1 && cloud_.size())
    {
        // touching disks of radius cR leave a gap of 2(1 - c)R: a cell of
        // water between them takes c <= 1 - h/d
        const scalar c = 1 - h_/(2*gMin(cloud_.radius));
        Info<< "ekijoka: note: 2D disks that touch close the pore between them; "
            << "a dense bed needs immersedBoundary.fluidRadiusRatio "
            << Foam::name(max(c, 0.0)).c_str() << " or less (a cell of water "
            << "between touching disks)" << endl;
    }
}


Foam::vector Foam::ekijoka::immersedBoundary::relative(const vector& r) const
{
    vector out(r);
    if (emptyDir_ >= 0) out[emptyDir_] = 0;
    return out;
}


Foam::scalar Foam::ekijoka::immersedBoundary::rampCentre(const scalar R) const
{
    // A ramp of half-width w centred on radius rho holds the volume of a
    // sphere of radius rho^3 + rho w^2 (a disk: rho^2 + w^2/3): centre it where
    // that equals the particle's volume, so that sum(phiS V) = V_p and the
    // buoyancy in the momentum-exchange load is right at any resolution.
    const scalar w = width_*h_;
    if (emptyDir_ >= 0)
    {
        return Foam::sqrt(max(sqr(R) - sqr(w)/3, sqr(0.1*R)));
    }
    scalar rho = R;
    for (int i = 0; i < 30; ++i)
    {
        const scalar step =
            (pow3(rho) + rho*sqr(w) - pow3(R))/(3*sqr(rho) + sqr(w));
        rho -= step;
        if (mag(step) < 1e-14*R) break;
    }
    return rho;
}


Foam::scalar Foam::ekijoka::immersedBoundary::solidFraction
(
    const scalar d,
    const scalar R,
    const scalar centre
) const
{
    const scalar shifted = d + R - centre;
    return min(max(0.5*(1 - shifted/(width_*h_)), 0.0), 1.0);
}


void Foam::ekijoka::immersedBoundary::locateCells()
{
    for (const label c : cells_)
    {
        nearest_[c] = -1;
        dist_[c] = GREAT;
        phiS_[c] = 0;
    }
    cells_.clear();

    const vectorField& C = mesh_.C();
    const scalar reach = (max(max(band_, width_), probe_) + 1)*h_;
    const boundBox& meshBb = mesh_.bounds();

    const cellLocator& locator = cellLocator::New(mesh_);
    // cellPointWeight (the probes' weights) takes the mesh's tet base
    // points, which the mesh finds on first use collectively (it syncs the
    // processor faces): find them here on every rank, or a rank that has
    // no probe of its own (a 2-rank ten Cate run at the start) hangs the
    // ranks that have one
    mesh_.tetBasePtIs();
    DynamicList<label> candidates;
    forAll(cloud_.id, p)
    {
        const point& xp = cloud_.position[p];
        const scalar R = fluidRadius(p);
        const vector half(R + reach, R + reach, R + reach);
        boundBox bb(xp - half, xp + half);
        if (emptyDir_ >= 0)
        {
            bb.min()[emptyDir_] = meshBb.min()[emptyDir_] - h_;
            bb.max()[emptyDir_] = meshBb.max()[emptyDir_] + h_;
        }
        candidates.clear();
        locator.centresInBox(bb, candidates);
        for (const label c : candidates)
        {
            const scalar d = mag(relative(C[c] - xp)) - R;
            if (d < reach && d < dist_[c])
            {
                if (nearest_[c] < 0) cells_.append(c);
                nearest_[c] = p;
                dist_[c] = d;
            }
        }
    }

    // Forcing stops where a cell has left every forcing band
    for (const label c : forcing_)
    {
        if (nearest_[c] < 0 || dist_[c] >= band_*h_) f_[c] = Zero;
    }
    forcing_.clear();
    probeCell_.clear();
    probePoint_.clear();
    probeWeights_.clear();

    scalarField centre(cloud_.size());
    forAll(centre, p)
    {
        centre[p] = rampCentre(fluidRadius(p));
    }
    for (const label c : cells_)
    {
        const scalar d = dist_[c];
        const label k = nearest_[c];
        phiS_[c] = solidFraction(d, fluidRadius(k), centre[k]);
        if (d < band_*h_)
        {
            forcing_.append(c);
            const label p = nearest_[c];
            const vector r = relative(C[c] - cloud_.position[p]);
            const vector n = r/max(mag(r), VSMALL);
            // probe at distance l from the surface, along the normal through c
            const point xProbe = C[c] + (probe_*h_ - d)*n;
            probePoint_.append(xProbe);
            const label pc = d > 0 ? locator.findCell(xProbe) : -1;
            probeCell_.append(pc);
            // the interpolation weights of the probe, kept until the
            // particles move (interpolationCellPoint would find them anew
            // in every corrector)
            if (pc >= 0)
            {
                probeWeights_.push_back(cellPointWeight(mesh_, xProbe, pc));
            }
        }
    }
    phiS_.correctBoundaryConditions();
    findRemoteProbes();
}


void Foam::ekijoka::immersedBoundary::findRemoteProbes()
{
    remoteProbe_.setSize(forcing_.size());
    remoteProbe_ = -1;
    servedRequest_.clear();
    servedWeights_.clear();
    nRequests_ = 0;
    if (!Pstream::parRun()) return;

    List<pointField> asked(Pstream::nProcs());
    DynamicList<point> mine;
    forAll(forcing_, i)
    {
        if (probeCell_[i] < 0 && dist_[forcing_[i]] > 0)
        {
            remoteProbe_[i] = mine.size();
            mine.append(probePoint_[i]);
        }
    }
    asked[Pstream::myProcNo()] = mine;
    Pstream::gatherList(asked);
    Pstream::scatterList(asked);
    label nAsked = 0;
    for (const pointField& a : asked) nAsked += a.size();
    couplingTraffic::add(sizeof(point)*nAsked);

    forAll(asked, proci)
    {
        if (proci == Pstream::myProcNo())
        {
            for (label& r : remoteProbe_)
            {
                if (r >= 0) r += nRequests_;
            }
        }
        else
        {
            const cellLocator& locator = cellLocator::New(mesh_);
            forAll(asked[proci], j)
            {
                const label c = locator.findCell(asked[proci][j]);
                if (c >= 0)
                {
                    servedRequest_.append(nRequests_ + j);
                    servedWeights_.push_back
                    (
                        cellPointWeight(mesh_, asked[proci][j], c)
                    );
                }
            }
        }
        nRequests_ += asked[proci].size();
    }
}


void Foam::ekijoka::immersedBoundary::innerMomentum
(
    const volScalarField& rho,
    const volVectorField& U,
    vectorField& P,
    vectorField& L
) const
{
    P.setSize(cloud_.size());
    L.setSize(cloud_.size());
    P = Zero;
    L = Zero;
    const vectorField& C = mesh_.C();
    const scalarField& V = mesh_.V();
    for (const label c : cells_)
    {
        const label p = nearest_[c];
        const vector m = innerDensity(c, rho)*U[c]*V[c];
        P[p] += m;
        L[p] += relative(C[c] - cloud_.position[p]) ^ m;
    }
}


void Foam::ekijoka::immersedBoundary::update
(
    const volScalarField& rho,
    volVectorField& U,
    const vector& g
)
{
    if (!active_) return;
    // Between coupling steps the particles have not moved: keep their cells
    if (ids_ != cloud_.id || located_ != cloud_.position)
    {
        locateCells();
        located_ = cloud_.position;
    }
    nearCellSteps_ += cells_.size();
    forcingCellSteps_ += forcing_.size();
    ++steps_;
    if (ids_ != cloud_.id)
    {
        // New (or first) set of particles: start the load averages afresh
        ids_ = cloud_.id;
        impulse_.setSize(cloud_.size());
        angImpulse_.setSize(cloud_.size());
        impulse_ = Zero;
        angImpulse_ = Zero;
        impulseTime_ = 0;
        startParticles(rho, U, g);
        innerMomentum(rho, U, momentum0_, angMomentum0_);
    }
}


void Foam::ekijoka::immersedBoundary::startParticles
(
    const volScalarField& rho,
    volVectorField& U,
    const vector& g
)
{
    // Without this, the first step's forcing would bring the fluid inside
    // from the flow's velocity to the particle's in one step, and the part
    // of that impulse the inner momentum does not weigh in (the forced
    // cells where phiS < 1) would kick the particle: a sphere placed at rest
    // in a shear flow spun at 0.3 rate/2 after one step, a disk spinning in
    // water at rest lost 60 % of its spin (37 % with this: the forced band
    // outside the surface is still set in motion at once).
    const vectorField& C = mesh_.C();
    for (const label c : cells_)
    {
        if (dist_[c] > 0) continue;
        const label p = nearest_[c];
        U[c] = cloud_.velocity[p]
          + (cloud_.omega[p] ^ relative(C[c] - cloud_.position[p]));
    }
    U.correctBoundaryConditions();

    // The load is sent one coupling step late: the first DEM step would see
    // gravity alone (a neutral particle sank at 0.4 g for that step and
    // kept the speed)
    const scalarField& V = mesh_.V();
    startForce_.setSize(cloud_.size());
    startForce_ = Zero;
    for (const label c : cells_)
    {
        startForce_[nearest_[c]] -= phiS_[c]*rho[c]*V[c]*g;
    }
}


void Foam::ekijoka::immersedBoundary::mixSolidDensity
(
    const volScalarField& rho,
    volScalarField& rhoP
)
{
    if (!solidMixture_) return;
    mixRatio_.setSize(cells_.size());
    forAll(cells_, i)
    {
        const label c = cells_[i];
        rhoP[c] += phiS_[c]*(cloud_.density[nearest_[c]] - rhoP[c]);
        mixRatio_[i] = rhoP[c]/rho[c];
    }
    rhoP.correctBoundaryConditions();
}


void Foam::ekijoka::immersedBoundary::mixSolidViscosity(volScalarField& mu) const
{
    if (!solidMixture_ || solidViscosity_ < 0) return;
    for (const label c : cells_)
    {
        mu[c] += phiS_[c]*(solidViscosity_ - mu[c]);
    }
    mu.correctBoundaryConditions();
}


void Foam::ekijoka::immersedBoundary::addForcing
(
    volVectorField& HbyA,
    const volScalarField& rAU
) const
{
    if (!active_) return;
    // f is zero outside the forcing cells (locateCells clears it there)
    for (const label c : forcing_)
    {
        HbyA[c] += rAU[c]*f_[c];
    }
    // A processor face interpolates HbyA between this rank's cell and the
    // copy of the neighbour's cell held in the patch: refresh the copy, or
    // the flux through the face misses the forcing on the other side. Only
    // the coupled patches: the others hold constrainHbyA's wall values.
    volVectorField::Boundary& bf = HbyA.boundaryFieldRef();
    const auto comms = Pstream::commsTypes::nonBlocking;
    const label nReq = Pstream::nRequests();
    forAll(bf, patchi)
    {
        if (bf[patchi].coupled()) bf[patchi].initEvaluate(comms);
    }
    if (Pstream::parRun()) Pstream::waitRequests(nReq);
    forAll(bf, patchi)
    {
        if (bf[patchi].coupled()) bf[patchi].evaluate(comms);
    }
}


void Foam::ekijoka::immersedBoundary::computeTargets(const volVectorField& U)
{
    const vectorField& C = mesh_.C();
    interpolationCellPoint<vector> interp(U);

    // Answer the other ranks' probes (nRequests_ is the same on all ranks, so
    // all of them take part in the reduction or none does)
    vectorField remote(nRequests_, Zero);
    scalarField found(nRequests_, 0);
    if (nRequests_ > 0)
    {
        forAll(servedRequest_, k)
        {
            remote[servedRequest_[k]] += interp.interpolate(servedWeights_[k]);
            found[servedRequest_[k]] += 1;
        }
        Pstream::listCombineGather(remote, plusEqOp<vector>());
        Pstream::listCombineScatter(remote);
        Pstream::listCombineGather(found, plusEqOp<scalar>());
        Pstream::listCombineScatter(found);
        couplingTraffic::add(2*(sizeof(vector) + sizeof(scalar))*nRequests_);
    }

    label probei = 0;   // probeWeights_ holds the on-rank probes in order
    forAll(forcing_, i)
    {
        const label c = forcing_[i];
        const label p = nearest_[c];
        const vector& vp = cloud_.velocity[p];
        const vector& w = cloud_.omega[p];
        const vector r = relative(C[c] - cloud_.position[p]);
        const scalar d = dist_[c];
        if (d <= 0)
        {
            Utarget_[c] = vp + (w ^ r);
            continue;
        }
        const vector n = r/mag(r);
        const vector us = vp + (w ^ (fluidRadius(p)*n));
        // Probe on another rank: its answer (averaged if the point is on a
        // processor face); outside the mesh: the surface velocity
        vector uProbe = us;
        if (probeCell_[i] >= 0)
        {
            uProbe = interp.interpolate(probeWeights_[probei++]);
        }
        else if (remoteProbe_[i] >= 0 && found[remoteProbe_[i]] > 0)
        {
            uProbe = remote[remoteProbe_[i]]/found[remoteProbe_[i]];
        }
        Utarget_[c] = us + (d/(probe_*h_))*(uProbe - us);
    }
}


void Foam::ekijoka::immersedBoundary::correct
(
    volVectorField& U,
    const volScalarField& rAU,
    const bool final
)
{
    if (!active_) return;
    computeTargets(U);
    scalar slip = 0;
    for (const label c : forcing_)
    {
        const vector du = Utarget_[c] - U[c];
        slip = max(slip, mag(du));
        f_[c] += du/rAU[c];
        if (final) U[c] = Utarget_[c];
    }
    if (final)
    {
        // what the last projection left of the no-slip condition, before
        // the forcing cells are set to their targets
        lastSlip_ = returnReduce(slip, maxOp<scalar>());
        U.correctBoundaryConditions();
    }
}





void Foam::ekijoka::immersedBoundary::computeLoads
(
    const volScalarField& rho,
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField& mu,
    const vector& g
)
{
    if (!active_) return;
    const scalar dt = mesh_.time().deltaTValue();
    const vectorField& C = mesh_.C();
    const scalarField& V = mesh_.V();
    const label n = cloud_.size();
    vectorField F(n, Zero), T(n, Zero);

    if (method_ == forceMethod::momentumExchange)
    {
        vectorField P, L;
        innerMomentum(rho, U, P, L);
        forAll(cells_, i)
        {
            const label c = cells_[i];
            const label k = nearest_[c];
            const vector r = relative(C[c] - cloud_.position[k]);
            // with solidMixture the pressure step accelerates a mixture of
            // density rhoP = mixRatio rho: the forcing acts on it as mixRatio f
            const scalar ratio =
                solidMixture_ && mixRatio_.size() == cells_.size() ? mixRatio_[i] : 1;
            const vector fc = -ratio*f_[c]*V[c] - phiS_[c]*rho[c]*V[c]*g;
            F[k] += fc;
            T[k] += r ^ fc;
        }
        F += (P - momentum0_)/dt;
        T += (L - angMomentum0_)/dt;
        momentum0_ = P;
        angMomentum0_ = L;
    }
    else
    {
        // The discrete gradient of phiS (not the analytic one): with it the
        // sum is a discrete integration by parts of the traction, and a
        // hydrostatic pressure gives sum(phiS grad p V) = buoyancy.
        const volTensorField gradU(fvc::grad(U));
        const volVectorField gradPhiSField(fvc::grad(phiS_));
        for (const label c : cells_)
        {
            const label k = nearest_[c];
            const vector r = relative(C[c] - cloud_.position[k]);
            const vector& gradPhiS = gradPhiSField[c];
            const tensor sigma =
                -p[c]*tensor::I + mu[c]*(gradU[c] + gradU[c].T());
            const vector fc = -(sigma & gradPhiS)*V[c];
            F[k] += fc;
            T[k] += r ^ fc;
        }
    }
    impulse_ += F*dt;
    angImpulse_ += T*dt;
    impulseTime_ += dt;
}


void Foam::ekijoka::immersedBoundary::addLoads(particleCloud& cloud)
{
    if (!active_ || ids_ != cloud.id) return;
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


void Foam::ekijoka::immersedBoundary::addScaled
(
    particleCloud& cloud,
    const vectorField& F,
    const vectorField& T
) const
{
    if (emptyDir_ < 0)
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
    const scalar t = mesh_.bounds().span()[emptyDir_];
    forAll(cloud.id, i)
    {
        const scalar c2 = sqr(radiusRatio_);
        const scalar ratio = 4*cloud.radius[i]/(3*t*c2);
        cloud.force[i] += ratio*F[i];
        cloud.torque[i] += 0.8*ratio*T[i]/c2;
    }
}


void Foam::ekijoka::immersedBoundary::saveState(carriedState& s) const
{
    if (!active_) return;
    s.ids = ids_;
    s.impulse = impulse_;
    s.angularImpulse = angImpulse_;
    s.impulseTime = impulseTime_;
    s.momentum = momentum0_;
    s.angularMomentum = angMomentum0_;
}


void Foam::ekijoka::immersedBoundary::carriedState::write(Ostream& os) const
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


void Foam::ekijoka::immersedBoundary::readState(const dictionary& dict)
{
    if (!active_ || !dict.isDict("immersedBoundary")) return;
    const dictionary& d = dict.subDict("immersedBoundary");
    ids_ = d.get<labelList>("ids");
    impulse_ = d.get<vectorField>("impulse");
    angImpulse_ = d.get<vectorField>("angularImpulse");
    impulseTime_ = d.get<scalar>("impulseTime");
    momentum0_ = d.get<vectorField>("momentum");
    angMomentum0_ = d.get<vectorField>("angularMomentum");
}


void Foam::ekijoka::immersedBoundary::printStatistics(Ostream& os) const
{
    if (!active_) return;
    const scalar n = max(steps_, scalar(1));
    os << "ekijoka: IB cells per step: near "
        << returnReduce(nearCellSteps_/n, sumOp<scalar>())
        << " forcing " << returnReduce(forcingCellSteps_/n, sumOp<scalar>())
        << " (all ranks)" << endl;
}
