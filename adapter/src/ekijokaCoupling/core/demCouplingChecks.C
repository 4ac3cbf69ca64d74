// demCoupling: checks of the set-up before the run and of the particles
// after every coupling step (see demCoupling.H)

#include <fstream>
#include <sstream>
#include "demCoupling.H"
#include "periodicLattice.H"
#include "dictionaryChecks.H"
#include "surfaceFields.H"
#include "fvc.H"
#include "SortableList.H"
#include "constants.H"
#include "IOdictionary.H"
#include "localEulerDdtScheme.H"
#include <cmath>

using Foam::constant::mathematical::pi;

namespace
{

Foam::string num(const Foam::scalar x)
{
    return Foam::name(x);
}

} // End anonymous namespace


Foam::scalar Foam::ekijoka::demCoupling::maxParticleSpeed() const
{
    scalar v = 0;
    for (const vector& u : cloud_.velocity) v = max(v, mag(u));
    // exchange local: each rank holds some of the particles
    return exchange_.valid() && exchange_->local()
      ? returnReduce(v, maxOp<scalar>()) : v;
}


bool Foam::ekijoka::demCoupling::readsSettledBed() const
{
    // a read_restart of its own file, not the solver's restart (${restartFile})
    const fileName deck = deckName_.isAbsolute()
      ? deckName_ : mesh_.time().globalPath()/deckName_;
    std::ifstream is(deck);
    std::string line;
    while (std::getline(is, line))
    {
        std::istringstream words(line.substr(0, line.find('#')));
        std::string command, file;
        if (words >> command >> file && command == "read_restart"
         && file.find("restartFile") == std::string::npos)
        {
            return true;
        }
    }
    return false;
}


void Foam::ekijoka::demCoupling::checkInitialParticles() const
{
    if (cloud_.size() == 0) return;
    const boundBox& bb = mesh_.bounds();   // global, no communication
    // Units: the coupling works in SI (LIGGGHTS units si). A solid particle
    // lighter than 10 kg/m^3 (air is 1.2) is a density given in g/cm^3; a
    // particle wider than the mesh is a diameter given in mm.
    const vector span = bb.span();
    scalar width = GREAT;
    for (direction d = 0; d < 3; ++d)
    {
        if (mesh_.geometricD()[d] > 0) width = min(width, span[d]);
    }
    forAll(cloud_.id, i)
    {
        const string who = "particle " + Foam::name(cloud_.id[i]);
        if (cloud_.density[i] < 10)
        {
            inputError
            (
                deckName_, "density", who + " has density " + num(cloud_.density[i])
              + " kg/m^3, lighter than any solid (units si)",
                "give densities in kg/m^3 (2500, not 2.5)"
            );
        }
        if (2*cloud_.radius[i] > width)
        {
            inputError
            (
                deckName_, "diameter", who + " has diameter "
              + num(2*cloud_.radius[i]) + " m, wider than the mesh ("
              + num(width) + " m; units si)",
                "give diameters in metres (0.01, not 10)"
            );
        }
    }

    // Overlaps: sweep along x over the particles sorted by x. Particles
    // placed touching overlap by round-off (1e-16 d); an overlap of 1 % of
    // d is a placement error, and its spring energy would fire the pair
    // apart at delta sqrt(k/m_eff) in the first DEM steps. A bed that the
    // deck reads from a LIGGGHTS restart (a deposition) is at rest on its
    // contacts: their overlaps carry its weight; 5 % is still an error.
    const bool settledBed = readsSettledBed();
    const scalar limit = settledBed ? 0.05 : 0.01;
    SortableList<scalar> x(cloud_.size());
    forAll(x, i) x[i] = cloud_.position[i].x();
    x.sort();
    const labelList& order = x.indices();
    const scalar rMax = max(cloud_.radius);
    // the spheres of one rigid body (fix rigid) overlap by design
    const std::vector<int> body = dem_->rigidBodies();
    const auto bodyOf = [&](const label i)
    {
        const label tag = cloud_.id[i];
        return tag >= 1 && tag <= label(body.size()) ? body[tag - 1] : 0;
    };
    forAll(order, a)
    {
        const label i = order[a];
        for (label b = a + 1; b < order.size(); ++b)
        {
            const label j = order[b];
            if (x[b] - x[a] > cloud_.radius[i] + rMax) break;
            if (bodyOf(i) > 0 && bodyOf(i) == bodyOf(j)) continue;
            const scalar dist = mag(cloud_.position[j] - cloud_.position[i]);
            const scalar overlap = cloud_.radius[i] + cloud_.radius[j] - dist;
            const scalar dMin = 2*min(cloud_.radius[i], cloud_.radius[j]);
            if (overlap > limit*dMin)
            {
                inputError
                (
                    deckName_, "create_atoms",
                    "particles " + Foam::name(cloud_.id[i]) + " and "
                  + Foam::name(cloud_.id[j]) + " overlap by "
                  + num(overlap/dMin*100) + " % of the diameter at the start ("
                  + Foam::name(cloud_.position[i]) + ", "
                  + Foam::name(cloud_.position[j]) + ")"
                  + (settledBed ? " (a bed read from a restart may overlap by 5 %)" : ""),
                    settledBed
                  ? "settle the bed with stiffer contacts"
                  : "place particles at least a diameter apart (centre to centre)"
                );
            }
        }
    }
}


void Foam::ekijoka::demCoupling::checkPeriodic() const
{
    const periodicLattice& lattice = periodicLattice::New(mesh_);
    vector lo, hi;
    FixedList<bool, 3> periodic;
    dem_->box(lo, hi, periodic);
    const boundBox bb(mesh_.points(), true);
    const char* axis[] = {"x", "y", "z"};
    const scalar tol = 1e-6*mag(bb.span());

    for (direction d = 0; d < 3; ++d)
    {
        // a 2D mesh's empty direction: LIGGGHTS's box there is its own
        if (mesh_.geometricD()[d] < 0) continue;
        const vector T = lattice.periodAlong(d);
        const bool cyclic = mag(T) > 0;
        const word dir(axis[d]);
        if (periodic[d] && !cyclic)
        {
            inputError
            (
                deckName_, "boundary",
                "the deck's box is periodic in " + dir + " but the mesh has no "
                "cyclic patches across " + dir + ": a particle leaving "
                "through one side would come back where the fluid has a wall",
                "make the mesh's " + dir + " faces a cyclic pair "
                "(blockMeshDict: type cyclic; neighbourPatch ...) or set "
                "boundary f in " + dir
            );
        }
        if (cyclic && !periodic[d])
        {
            inputError
            (
                deckName_, "boundary",
                "the mesh is periodic in " + dir + " (cyclic patches) but the "
                "deck's box is not: the fluid would carry a particle through "
                "the patch that LIGGGHTS keeps out",
                "set boundary p in " + dir + " (e.g. boundary p p f)"
            );
        }
        if (!cyclic) continue;
        if (mag(T) - mag(T[d]) > tol)
        {
            inputError
            (
                "constant/polyMesh/boundary", "cyclic",
                "the cyclic pair across " + dir + " is separated by "
              + Foam::name(T) + ", not along " + dir + " as LIGGGHTS's "
                "periodic box is",
                "make the cyclic patches faces of a box along x, y or z"
            );
        }
        if
        (
            mag(lo[d] - bb.min()[d]) > tol || mag(hi[d] - bb.max()[d]) > tol
        )
        {
            inputError
            (
                deckName_, "region",
                "the periodic box is " + num(lo[d]) + " - " + num(hi[d])
              + " m in " + dir + ", the mesh " + num(bb.min()[d]) + " - "
              + num(bb.max()[d]) + " m: the periods of the two codes differ "
                "(" + num(hi[d] - lo[d]) + " m against " + num(mag(T)) + " m)",
                "make the deck's region block span the mesh exactly in " + dir
            );
        }
    }

    // A flow driven by a mean gradient needs somewhere to go round
    if (lattice.periodic()) return;
    // (the solver's fvOptions, read from constant/ or system/ before this)
    if (!mesh_.foundObject<IOdictionary>("fvOptions")) return;
    const IOdictionary& options = mesh_.lookupObject<IOdictionary>("fvOptions");
    for (const entry& e : options)
    {
        if
        (
            e.isDict()
         && e.dict().getOrDefault<word>("type", word::null) == "meanVelocityForce"
        )
        {
            inputError
            (
                options.instance()/"fvOptions", e.keyword(),
                "drives the flow by a mean pressure gradient, but the mesh has "
                "no cyclic patches: the driven flow has nowhere to go",
                "make the mesh periodic along the flow (cyclic patches, and "
                "boundary p in the deck), or drive it by an inlet"
            );
        }
    }
}


void Foam::ekijoka::demCoupling::checkStability(const Time& runTime) const
{
    // 0. One time for all cells: the DEM advances every particle by the same
    // step, and the IB's loads are rates over it
    if (fv::localEulerDdt::enabled(mesh_))
    {
        inputError
        (
            "system/fvSchemes", "ddtSchemes.default",
            "localEuler (local time stepping) gives every cell its own time "
            "step; the particles need one time for the whole flow",
            "use Euler (or CrankNicolson) with particles; local time stepping "
            "suits steady flows without them"
        );
    }
    const dictionary& control = runTime.controlDict();
    const bool adjust = control.getOrDefault<Switch>("adjustTimeStep", false);
    const scalar dt = runTime.deltaTValue();
    const scalar dtCoupling = couplingInterval_*dt;

    // 1. Courant numbers of a fixed step (with adjustTimeStep interFoam and
    // adjustDeltaT adapt the step to maxCo, fluid and particles). Limit 1:
    // the explicit MULES advection of the volume fraction is bounded only
    // for Co <= 1, and the IB, which finds the particles' cells once per
    // coupling interval, must not see a particle jump over a cell (its
    // momentum-exchange load differences the inner momentum of two
    // positions, which would no longer overlap).
    if (!adjust)
    {
        scalar Co = 0;
        if (mesh_.foundObject<surfaceScalarField>("phi"))
        {
            const surfaceScalarField& phi =
                mesh_.lookupObject<surfaceScalarField>("phi");
            const scalarField sumPhi
            (
                fvc::surfaceSum(mag(phi))().primitiveField()
            );
            Co = 0.5*gMax(sumPhi/mesh_.V().field())*dt;
        }
        // and |U| dt/h of the initial cell velocities: interFoam projects
        // phi before its first step, so a flow that phi cannot show yet
        // (a velocity set in 0/U) is still seen
        if (mesh_.foundObject<volVectorField>("U"))
        {
            const vectorField& U = mesh_.lookupObject<volVectorField>("U");
            const scalarField& V = mesh_.V();
            scalar thickness = 0;
            for (direction d = 0; d < 3; ++d)
            {
                if (mesh_.geometricD()[d] < 0) thickness = mesh_.bounds().span()[d];
            }
            scalar CoU = 0;
            forAll(U, c)
            {
                const scalar h = thickness > 0
                    ? Foam::sqrt(V[c]/thickness) : Foam::cbrt(V[c]);
                CoU = max(CoU, mag(U[c])*dt/h);
            }
            Co = max(Co, returnReduce(CoU, maxOp<scalar>()));
        }
        if (Co > 1)
        {
            inputError
            (
                "system/controlDict", "deltaT",
                "the initial flow's Courant number is " + num(Co) + " at deltaT "
              + num(dt) + " (limit 1: the volume-fraction advection is bounded "
                "only below it)",
                "set deltaT " + num(0.5*dt/Co) + " or adjustTimeStep yes"
            );
        }
        const scalar vMax = maxParticleSpeed();
        const scalar CoP = cellSize_ > 0 ? vMax*dtCoupling/cellSize_ : 0;
        if (CoP > 1)
        {
            inputError
            (
                "system/controlDict", "deltaT",
                "a particle at " + num(vMax) + " m/s crosses " + num(CoP)
              + " cells (h = " + num(cellSize_) + " m) per coupling interval of "
              + num(dtCoupling) + " s (limit 1 cell: the IB would see it jump)",
                "set deltaT " + num(0.5*cellSize_/(vMax*couplingInterval_))
              + " or smaller, or adjustTimeStep yes"
            );
        }
    }

    // 2. DEM step against the contact of the two lightest particles (hooke
    // spring-dashpot, m_eff = m/2; a single particle meets only walls,
    // m_eff = m). The contact oscillator's rate is omega0 = sqrt(k/m_eff)
    // (underdamped, duration t_c = pi/sqrt(k/m_eff - (gamma/2m_eff)^2)) or
    // its fast decay gamma/2m + sqrt((gamma/2m)^2 - k/m) (overdamped);
    // velocity Verlet is unstable above 2/rate. We ask for 0.2 of that, as
    // the angle-of-repose study does (about 8 steps per undamped contact).
    scalar tContact = 0;
    if (cloud_.size())
    {
        // a sphere of a rigid body (fix rigid) moves with the body's mass
        const std::vector<int> body = dem_->rigidBodies();
        const auto bodyOf = [&](const label i)
        {
            const label tag = cloud_.id[i];
            return tag >= 1 && tag <= label(body.size()) ? body[tag - 1] : 0;
        };
        Map<scalar> bodyMass;
        forAll(cloud_.id, i)
        {
            if (bodyOf(i) > 0) bodyMass(bodyOf(i)) += cloud_.mass(i);
        }
        scalar mMin = GREAT;
        forAll(cloud_.id, i)
        {
            mMin = min(mMin, bodyOf(i) > 0 ? bodyMass[bodyOf(i)] : cloud_.mass(i));
        }
        const scalar mEff = cloud_.size() > 1 ? 0.5*mMin : mMin;
        double kn = 0, gamman = 0;
        bool perMass = false;
        if (!dem_->normalContact(kn, gamman, perMass))
        {
            Info<< "ekijoka: DEM step against the contact duration: not checked "
                << "(the deck sets no kn: only hooke/stiffness is checked)" << endl;
        }
        else
        {
            const scalar gamma = perMass ? gamman*mEff : gamman;
            const scalar w0sq = kn/mEff;
            const scalar decay = gamma/(2*mEff);
            const scalar rate = sqr(decay) < w0sq
                ? Foam::sqrt(w0sq) : decay + Foam::sqrt(sqr(decay) - w0sq);
            if (sqr(decay) < w0sq)
            {
                tContact = pi/Foam::sqrt(w0sq - sqr(decay));
            }
            const scalar dtMax = 0.2*2/rate;
            const string contact =
                "kn " + num(kn) + " N/m, " + (perMass ? "gamman " : "gamman_abs ")
              + num(gamman) + ", lightest m_eff " + num(mEff) + " kg: "
              + (tContact > 0
                    ? "contact duration " + num(tContact) + " s"
                    : string("overdamped"));
            if (demTimeStep_ > dtMax*(1 + 1e-9))
            {
                inputError
                (
                    deckName_, "timestep",
                    "the DEM step " + num(demTimeStep_) + " s is above 0.2 of "
                    "the critical step 2/omega = " + num(2/rate) + " s (" + contact
                  + "); it would be unstable or inaccurate",
                    "set timestep " + num(dtMax) + " or smaller (or a softer kn)"
                );
            }
            Info<< "ekijoka: DEM contact: " << contact.c_str() << ", "
                << label(tContact > 0 ? tContact/demTimeStep_ : 0)
                << " DEM steps per contact" << endl;
        }
    }

    // 3. Coupling interval against the contact duration. Not refused: the
    // DEM resolves the contact in its own steps; the fluid sees a collision
    // only as a jump between two coupling steps, with its load held over the
    // contact. That limits accuracy, not stability (Kempe & Froehlich 2012
    // stretch collisions over about ten fluid steps for accuracy).
    if (tContact > 0 && dtCoupling > tContact)
    {
        Info<< "ekijoka: note: the coupling interval " << dtCoupling
            << " s is longer than a contact (" << tContact << " s): the fluid's "
            << "load is held constant through a collision" << endl;
    }

    // 5. Viscous number of the IB forcing (IB only; noted, not refused). The
    // forcing of a step answers the flow of the step before, so the fluid the
    // viscous term drags along in one step (nu dt/h^2 cells deep) is lagged.
    // ten Cate terminal speeds: E2 at d/h 8 7.1 % slow at 0.125, 3.7 % at
    // 0.062; E1 at d/h 6 5 % slow at 0.24, 1.2 % at 0.12, +0.1 % at 0.06.
    // The benchmarks keep it at 1/16.
    if (cellSize_ > 0 && mesh_.foundObject<IOdictionary>("transportProperties"))
    {
        const dictionary& tp =
            mesh_.lookupObject<IOdictionary>("transportProperties");
        // the first phase of a two-phase mixture (the liquid), or the fluid
        const wordList phases(tp.getOrDefault<wordList>("phases", wordList()));
        const dictionary& fluid =
            phases.size() && tp.isDict(phases[0]) ? tp.subDict(phases[0]) : tp;
        if (fluid.found("nu"))
        {
            const scalar nu = dimensionedScalar("nu", dimViscosity, fluid).value();
            const scalar Vn = nu*dt/sqr(cellSize_);
            if (Vn > 0.07)
            {
                Info<< "ekijoka: note: the viscous number nu deltaT/h^2 is " << Vn
                    << " (nu " << nu << " m^2/s): above about 0.07 the lagged "
                    << "forcing drags extra fluid along (a settling sphere 7 % "
                    << "slow at 0.125); deltaT " << 0.0625*sqr(cellSize_)/nu
                    << " s keeps it at 1/16" << endl;
            }
        }
    }

    // 4. Particle size against the cell size (IB only). The solid fraction
    // ramps over solidWidth cells either side of its centre; below
    // d/h = 2.52 w (3D; 2.31 w in 2D) no cell is fully solid (phiS < 1
    // everywhere: the ramp's centre radius rho solves rho^3 + rho w^2 = R^3
    // and phiS reaches 1 only if rho >= w) and the particle is all surface.
    if (cellSize_ > 0 && cloud_.size() && ibDict_.valid())
    {
        const dictionary& ib = ibDict_->subDict("immersedBoundary");
        const scalar w = ib.getOrDefault<scalar>("solidWidth", 1);
        const bool twoD = mesh_.nGeometricD() == 2;
        const scalar dhMin = (twoD ? 2.31 : 2.52)*w;
        // the fluid sees fluidRadiusRatio x the radius (2D beds)
        const scalar c = ib.getOrDefault<scalar>("fluidRadiusRatio", 1);
        const scalar dh = 2*c*min(cloud_.radius)/cellSize_;
        if (dh < dhMin)
        {
            inputError
            (
                deckName_, "diameter",
                "the smallest particle is " + num(dh) + " cells across"
              + (c != 1 ? " as the fluid sees it (fluidRadiusRatio " + num(c) + ")" : "")
              + " (h = " + num(cellSize_) + " m); the immersed boundary needs at least "
              + num(dhMin) + " (no cell would be fully solid with solidWidth "
              + num(w) + ")",
                "refine the mesh to h <= " + num(2*c*min(cloud_.radius)/dhMin)
              + " m, or use larger particles"
              + (c != 1 ? ", or a larger fluidRadiusRatio" : "")
              + ", or run without immersedBoundary"
            );
        }
        Info<< "ekijoka: smallest particle: d/h = " << dh;
        if (dh < 4)
        {
            // bench-drag: C_D 9-36 % high at d/h = 4 (README)
            Info<< " (coarse: about 6 cells per diameter are needed for "
                << "drag within 10 %)";
        }
        Info<< endl;
    }
}


Foam::string Foam::ekijoka::demCoupling::checkParticles
(
    const labelList& outside,
    label* which
) const
{
    const scalar vMax = guards_.valid() ? guards_->maxVelocity() : GREAT;
    auto finite = [](const vector& v)
    {
        return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
    };
    auto lastCell = [&](const label i) -> string
    {
        if (which)
        {
            *which = i;
            return string();
        }
        // the cell the particle was in at the last good step
        const label k = lastGoodCloud_.id.find(cloud_.id[i]);
        return k >= 0
            ? ", last in " + guards_->describeCell(lastGoodCloud_.position[k])
            : string();
    };
    forAll(cloud_.id, i)
    {
        const string who = "particle " + Foam::name(cloud_.id[i]);
        if
        (
            !finite(cloud_.position[i]) || !finite(cloud_.velocity[i])
         || !finite(cloud_.omega[i])
        )
        {
            return who + " has a non-finite state (x " + Foam::name(cloud_.position[i])
              + ", v " + Foam::name(cloud_.velocity[i]) + ")" + lastCell(i);
        }
        if (mag(cloud_.velocity[i]) > vMax)
        {
            return who + " at " + Foam::name(cloud_.position[i]) + " moves at "
              + Foam::name(mag(cloud_.velocity[i])) + " m/s, above the bound "
              + Foam::name(vMax) + " m/s (guards.maxVelocity)" + lastCell(i);
        }
    }
    if (outside.size())
    {
        const label i = outside[0];
        const boundBox& bb = mesh_.bounds();   // global, no communication
        return "particle " + Foam::name(cloud_.id[i]) + " left the mesh "
          + Foam::name(bb.min()) + " - " + Foam::name(bb.max()) + ": now at "
          + Foam::name(cloud_.position[i]) + lastCell(i);
    }
    return string();
}


void Foam::ekijoka::demCoupling::warnLightParticles
(
    const scalar referenceDensity
) const
{
    // The coupling is explicit: the fluid's load answers the particle's last
    // step. LIGGGHTS integrates rho + C_V rho_f and gets C_V rho_f a back,
    // lagged. Measured: grains (3.65 rho_f with C_V 1) and a sphere of SG 0.5
    // with C_V 1.5 (2.0) hold; the spheres of a light rigid body, whose mass
    // is spread over their sum (243 kg/m^3 for the liquefaction scene's pipe
    // of SG 0.5), blew up with C_V 1 (1.24) and 0.3 (0.54) and held with
    // C_V 2 (2.24). A lone disk of SG 0.3 with C_V 1.5 (1.8) ran the 40 steps
    // of tests/test_guards.py: the bound is not sharp, hence a warning
    scalar lightest = GREAT;
    forAll(cloud_.density, i) lightest = min(lightest, cloud_.density[i]);
    reduce(lightest, minOp<scalar>());
    if (lightest == GREAT) return;
    const scalar integrated = (lightest + addedDensity_)/referenceDensity;
    if (integrated >= 2) return;
    const scalar needed = 2 - lightest/referenceDensity;
    Info<< "ekijoka: warning: the lightest particle (" << lightest
        << " kg/m^3) integrates " << integrated << " times referenceDensity "
        << "with its virtual mass, under 2 (the explicit coupling of a light "
        << "body's spheres blew up at 1.24 and held at 2.24); fix: "
        << "immersedBoundary { virtualMass "
        << std::ceil(10*needed)/10 << "; } (or more) in " << dictFile_
        << endl;
}

