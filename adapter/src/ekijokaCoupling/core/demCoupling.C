#include "demCoupling.H"
#include "restartMark.H"
#include "periodicLattice.H"
#include "dictionaryChecks.H"
#include "deckFile.H"
#include "IOdictionary.H"
#include "boundBox.H"
#include "cellLocator.H"
#include "localExchange.H"
#include "Map.H"
#include <cmath>
#include <sstream>

Foam::ekijoka::demCoupling::demCoupling
(
    const fvMesh& mesh,
    const sceneProperties& scene
)
:
    mesh_(mesh),
    scene_(scene),
    g_(scene.g()),
    dictFile_("constant/demProperties"),
    active_(false),
    couplingInterval_(1),
    demTimeStep_(0),
    uncoupledTime_(0),
    ib_(nullptr),
    addedDensity_(0),
    weightedOnce_(false),
    frame_(mesh),
    couplingTime_(0),
    progress_(mesh.time().value()),
    cellSize_(0)
{
    IOobject io
    (
        "demProperties", mesh.time().constant(), mesh,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (!scene.particles() || !io.typeHeaderOk<IOdictionary>(true))
    {
        // the scene checked that demProperties exists with particles DEM
        Info<< "ekijoka: DEM off (scene: particles none)" << endl;
        printActiveParts();
        return;
    }
    active_ = true;
    read(IOdictionary(io));
    if (frame_.active())
    {
        if (scene.fluid() != sceneProperties::waterAir)
        {
            inputError
            (
                scene.dictFile(), "fluid",
                "a shaken container (tabulatedAccelerationSource) is carried to "
                "the particles by interIbDemFoam only",
                "set fluid waterAir (interIbDemFoam), or remove the fvOption"
            );
        }
        // the whole run inside the table, said now rather than mid-run
        const Time& runTime = mesh.time();
        frame_.value(runTime.startTime().value());
        frame_.value(runTime.endTime().value());
        frame_.print();
    }
}


void Foam::ekijoka::demCoupling::read(const dictionary& dict)
{
    checkKeys
    (
        dict,
        {
            "deck", "couplingInterval", "exchange", "prescribedLoad",
            "immersedBoundary", "guards"
        },
        dictFile_
    );

    const fileName caseDir = mesh_.time().globalPath();
    const fileName deck = readDeck(dict, dictFile_, caseDir, deckName_);

    couplingInterval_ = readOptional<label>(dict, "couplingInterval", 1, dictFile_);
    if (couplingInterval_ < 1)
    {
        inputError
        (
            dictFile_, "couplingInterval", "must be at least 1, not "
          + Foam::name(couplingInterval_), "set couplingInterval 1;"
        );
    }
    const word exchangeName =
        readOptional<word>(dict, "exchange", "allToAll", dictFile_);
    if (dict.found("prescribedLoad"))
    {
        if (!dict.isDict("prescribedLoad"))
        {
            inputError
            (
                dictFile_, "prescribedLoad", "must be a dictionary",
                "write prescribedLoad { weightFactor 1; }"
            );
        }
        load_.reset(new prescribedLoad(dict.subDict("prescribedLoad"), dictFile_));
    }

    if (dict.found("immersedBoundary"))
    {
        if (!dict.isDict("immersedBoundary"))
        {
            inputError
            (
                dictFile_, "immersedBoundary", "must be a dictionary",
                "write immersedBoundary { force momentumExchange; }"
            );
        }
        if (!scene_.immersedBoundary())
        {
            inputError
            (
                dictFile_, "immersedBoundary",
                "the scene has coupling none (" + scene_.dictFile() + ")",
                "set coupling immersedBoundary in " + scene_.dictFile()
              + ", or remove the immersedBoundary sub-dictionary"
            );
        }
        // keep the whole dictionary, so that messages name "immersedBoundary.key"
        ibDict_.reset(new dictionary(dict));
    }
    else if (scene_.immersedBoundary())
    {
        // coupling immersedBoundary without a sub-dictionary: the defaults
        ibDict_.reset(new dictionary(dict));
        ibDict_->add("immersedBoundary", dictionary());
    }

    if (dict.found("guards"))
    {
        if (!dict.isDict("guards"))
        {
            inputError
            (
                dictFile_, "guards", "must be a dictionary",
                "write guards { maxVelocity 20; }"
            );
        }
        // the whole dictionary, so that messages name "guards.key"
        guardsDict_.reset(new dictionary(dict));
    }

    restartFile_ = findRestart();
    // exchange local: LIGGGHTS cuts its box as OpenFOAM did, where it can
    const std::string preamble =
        exchangeName == "local"
      ? localExchange::processorsCommand(mesh_.time()) : std::string();
    dem_.reset
    (
        new liggghtsDriver(deck, caseDir/"log.liggghts", restartFile_, preamble)
    );
    if (!dem_->hasAtomMap())
    {
        inputError
        (
            deckName_, "atom_modify", "the coupling finds particles by tag",
            "add 'atom_modify map array' before the simulation box is created"
        );
    }
    if (!dem_->hasCouplingFix())
    {
        inputError
        (
            deckName_, "fix couple/cfd", "the deck does not define the coupling fixes",
            "add 'fix cfd all couple/cfd couple_every 1 mpi' and "
            "'fix cfd2 all couple/cfd/force transfer_density yes'"
        );
    }
    checkDeckReadsRestart(deckName_, restartFile_, dem_->step());
    dem_->run(0);
    demTimeStep_ = dem_->timeStep();
    scene_.checkDeckGravity(dem_(), deckName_);
    checkPeriodic();

    exchange_ = particleExchange::New(exchangeName, dem_(), mesh_, dictFile_);
    if
    (
        exchange_->local() && Pstream::parRun()
     && periodicLattice::New(mesh_).periodic()
    )
    {
        // it sends a particle to the ranks its own box reaches, not to those
        // its images across a cyclic patch reach
        inputError
        (
            dictFile_, "exchange",
            "local does not yet send particles to the ranks that their "
            "periodic images reach (the mesh has cyclic patches)",
            "use exchange allToAll; with cyclic patches"
        );
    }
    // exchange local: every particle on every rank until the IB's reach is
    // known (attach): the checks before the run see them all
    exchange_->setHalo(GREAT, 0);
    {
        stepTimes::scope t(times_, stepTimes::exchange);
        receive();
    }
    if (restartFile_.size())
    {
        restoreState();
        cloud_.newTag = labelMax;   // none is new to the run
    }
    locate(true);
    if (restartFile_.empty())
    {
        checkInitialParticles();
    }

    writer_.reset(new particleWriter(caseDir, mesh_.time().timeIndex() > 0));
    printActiveParts();
}


void Foam::ekijoka::demCoupling::locate(const bool atStart)
{
    if (exchange_->local())
    {
        locateLocal(atStart);
        return;
    }
    const label me = Pstream::myProcNo();
    const label nobody = Pstream::nProcs();
    labelList owner(cloud_.size(), nobody);
    const cellLocator& locator = cellLocator::New(mesh_);
    forAll(cloud_.id, i)
    {
        if (locator.findCell(cloud_.position[i]) >= 0) owner[i] = me;
    }
    // A centre on a processor face may be found by two ranks: lowest wins
    Pstream::listCombineGather(owner, minEqOp<label>());
    Pstream::listCombineScatter(owner);
    couplingTraffic::add(2*sizeof(label)*owner.size());

    owned_.setSize(owner.size());
    DynamicList<label> outside;
    forAll(owner, i)
    {
        owned_[i] = (owner[i] == me);
        if (owner[i] == nobody && !atStart)
        {
            outside.append(i);
        }
        else if (owner[i] == nobody)
        {
            const boundBox bb(mesh_.points(), true);
            const string where =
                "particle " + Foam::name(cloud_.id[i]) + " at "
              + Foam::name(cloud_.position[i]) + " is outside the mesh "
              + Foam::name(bb.min()) + " - " + Foam::name(bb.max());
            inputError
            (
                deckName_, "create_atoms", where,
                "place every particle inside the fluid mesh (or enlarge the mesh)"
            );
        }
    }
    if (!atStart)
    {
        const string why = checkParticles(outside);
        if (!why.empty())
        {
            fail
            (
                why,
                outside.size()
              ? "keep the particles in the mesh: walls in the deck at the mesh "
                "boundary (fix wall/gran), or a larger mesh"
              : "reduce deltaT (or maxCo with adjustTimeStep) and restart from the "
                "last good state; light particles need virtualMass (IB)"
            );
        }
    }
}


void Foam::ekijoka::demCoupling::receive()
{
    const vectorField previous(cloud_.velocity);
    const vectorField previousOmega(cloud_.omega);
    const labelList previousIds(cloud_.id);
    exchange_->receive(cloud_);
    // LIGGGHTS wraps a periodic centre into its box only when it
    // re-neighbours: until then it may be a skin beyond the cyclic patch
    periodicLattice::New(mesh_).wrap(cloud_.position);
    if (exchange_->local())
    {
        // its loads stay with each particle (output): so does a shaken
        // frame's inertial force in them
        frameForce_ = byId(previousIds, frameForce_, cloud_.id);
    }
    if (addedDensity_ <= 0) return;
    weighNewParticles();
    forAll(cloud_.id, i) cloud_.density[i] -= addedDensity_;

    // The lagged accelerations, of the particles that were there before
    // (a particle LIGGGHTS inserted starts from zero). With exchange local
    // a particle's holder needs it: one LIGGGHTS moved here from a rank
    // whose cells it did not reach comes with its old velocity
    labelList beforeIds(previousIds);
    vectorField beforeV(previous), beforeOmega(previousOmega);
    if (exchange_->local() && Pstream::parRun() && couplingTime_ > 0)
    {
        previousFromOtherRanks(beforeIds, beforeV, beforeOmega);
    }
    acceleration_ = vectorField(cloud_.size(), Zero);
    angularAcceleration_ = vectorField(cloud_.size(), Zero);
    Map<label> before(2*beforeIds.size());
    forAll(beforeIds, j) before.insert(beforeIds[j], j);
    forAll(cloud_.id, i)
    {
        const auto j = before.cfind(cloud_.id[i]);
        if (!j.found() || couplingTime_ <= 0) continue;
        acceleration_[i] = (cloud_.velocity[i] - beforeV[*j])/couplingTime_;
        angularAcceleration_[i] =
            (cloud_.omega[i] - beforeOmega[*j])/couplingTime_;
    }
    if (exchange_->local())
    {
        // its loads stay with each particle (output): so does their
        // virtual-mass term
        virtualMassForce_ = byId(previousIds, virtualMassForce_, cloud_.id);
        virtualMassTorque_ = byId(previousIds, virtualMassTorque_, cloud_.id);
    }
}


void Foam::ekijoka::demCoupling::weighNewParticles()
{
    // Particles LIGGGHTS inserted since the last coupling step come with
    // their own density: give them the virtual mass too (the same set
    // command on every rank, so the ranks gather what each one found)
    DynamicList<label> ids;
    DynamicList<scalar> rho;
    labelHashSet mine;
    forAll(cloud_.id, i)
    {
        if (!weighted_.found(cloud_.id[i]))
        {
            ids.append(cloud_.id[i]);
            rho.append(cloud_.density[i]);
            mine.insert(cloud_.id[i]);
        }
    }
    List<labelList> allIds(Pstream::nProcs());
    List<scalarList> allRho(Pstream::nProcs());
    allIds[Pstream::myProcNo()] = ids;
    allRho[Pstream::myProcNo()] = rho;
    Pstream::gatherList(allIds);
    Pstream::scatterList(allIds);
    Pstream::gatherList(allRho);
    Pstream::scatterList(allRho);
    label n = 0;
    forAll(allIds, proci)
    {
        forAll(allIds[proci], k)
        {
            const label id = allIds[proci][k];
            if (!weighted_.insert(id)) continue;    // found by another rank
            std::ostringstream cmd;
            cmd.precision(17);
            cmd << "set atom " << id << " density "
                << allRho[proci][k] + addedDensity_;
            dem_->command(cmd.str());
            ++n;
        }
    }
    // the cloud holds what LIGGGHTS now integrates (receive takes it off)
    if (n)
    {
        forAll(cloud_.id, i)
        {
            if (mine.found(cloud_.id[i])) cloud_.density[i] += addedDensity_;
        }
        if (weightedOnce_)
        {
            Info<< "ekijoka: virtual mass: " << n << " particle(s) inserted by "
                << "LIGGGHTS now integrate the density + " << addedDensity_
                << " kg/m^3" << endl;
        }
    }
    weightedOnce_ = true;
}


void Foam::ekijoka::demCoupling::attach(immersedBoundary& ib)
{
    ib_ = &ib;
    if (ib.solidMixture() && scene_.fluid() != sceneProperties::waterAir)
    {
        inputError
        (
            dictFile_, "immersedBoundary.solidMixture",
            "needs a fluid whose density the pressure step takes from a field "
            "(interIbDemFoam); pimpleIbDemFoam's single phase has one density",
            "remove solidMixture, or run fluid waterAir (interIbDemFoam)"
        );
    }
    if (!active_) return;
    // the load's sums over the ranks go by particle, where the exchange
    // has put them
    ib.setShareSum
    (
        [this](scalarField& values) { exchange_->sumShares(cloud_, values); }
    );
    cellSize_ = ib.active() ? ib.cellSize() : 0;
    checkStability(mesh_.time());
    guards_.reset
    (
        new runGuards
        (
            mesh_, guardsDict_.valid() ? &guardsDict_->subDict("guards") : nullptr,
            dictFile_, g_, maxParticleSpeed(),
            restartState_.valid()
          ? restartState_->getOrDefault<scalar>("maxVelocity", 0) : 0
        )
    );
    if (restartState_.valid())
    {
        ib.readState(restartState_());
    }
    if (ib.virtualMassDensity() > 0)
    {
        attachVirtualMass(ib.virtualMassDensity());
        warnLightParticles(ib.referenceDensity());
    }
    restartState_.clear();
    localise();
    guards_->keep();
    takeState(lastGood_);
    lastGoodCloud_ = cloud_;
    // the traffic per coupling step counts the coupling steps only
    couplingTraffic::counter() = couplingTraffic();
}


void Foam::ekijoka::demCoupling::attachVirtualMass(const scalar addedDensity)
{
    addedDensity_ = addedDensity;
    if (restartFile_.size())
    {
        // the restart holds the densities LIGGGHTS integrated (with C_V rho)
        cloud_.density -= addedDensity_;
        weighted_.insert(cloud_.id);
        weightedOnce_ = true;
        Info<< "ekijoka: virtual mass: restarted with the particle density + "
            << addedDensity_ << " kg/m^3 in LIGGGHTS" << endl;
        return;
    }
    // rho' = rho + C_V rho_ref for every particle (one set command each:
    // atom-style variables cannot read the radius between runs)
    weighNewParticles();
    cloud_.density -= addedDensity_;
    // fix rigid weighed its bodies at the set-up run, before the virtual
    // mass: without it in a body's mass the virtual-mass force (lagged)
    // would be a bare explicit added mass, unstable for a light body. The
    // first run sets up again (pre yes) and weighs them with it (a restart
    // reads the densities with it: weighed right at its set-up)
    if (dem_->reweighRigidBodies())
    {
        Info<< "ekijoka: virtual mass: fix rigid weighs its bodies with it"
            << endl;
    }
    if (acceleration_.size() != cloud_.size())
    {
        acceleration_ = vectorField(cloud_.size(), Zero);
        angularAcceleration_ = vectorField(cloud_.size(), Zero);
    }
    Info<< "ekijoka: virtual mass: LIGGGHTS integrates the particle density + "
        << addedDensity_ << " kg/m^3" << endl;
}


void Foam::ekijoka::demCoupling::printActiveParts() const
{
    Info<< "ekijoka: active parts: fluid "
        << (
               scene_.fluid() == sceneProperties::waterAir
             ? "interFoam (VoF)" : "pimpleFoam (single phase, no volume fraction)"
           );
    if (!active_)
    {
        Info<< ", DEM off, exchange off, prescribed load none, IB off" << endl;
        return;
    }
    Info<< ", DEM LIGGGHTS (" << dem_->deck().name() << ", "
        << cloud_.size() << " particles, dt " << demTimeStep_ << " s)"
        << ", exchange " << exchange_->type()
        << " every " << couplingInterval_ << " CFD step(s)"
        << ", prescribed load ";
    if (load_.valid()) load_->print(Info);
    else Info<< "none";
    Info<< ", IB " << (ibDict_.valid() ? "on" : "off") << endl;
}


void Foam::ekijoka::demCoupling::checkDeltaT(const Time& runTime) const
{
    if (!active_) return;
    const bool adjust =
        runTime.controlDict().getOrDefault<Switch>("adjustTimeStep", false);
    if (adjust) return;
    const scalar dt = runTime.deltaTValue();
    const scalar n = dt/demTimeStep_;
    if (n < 0.5 || mag(n - std::round(n)) > 1e-6*n)
    {
        const scalar fixed = max(1.0, std::round(n))*demTimeStep_;
        inputError
        (
            "system/controlDict", "deltaT",
            "deltaT " + Foam::name(dt) + " is not a whole multiple of the DEM "
            "time step " + Foam::name(demTimeStep_) + " (timestep in "
          + deckName_ + ")",
            "set deltaT " + Foam::name(fixed) + " or change the deck's timestep"
        );
    }
    Info<< "ekijoka: " << couplingInterval_*std::lround(n)
        << " DEM steps per coupling step" << endl;
}


void Foam::ekijoka::demCoupling::adjustDeltaT(Time& runTime) const
{
    if (!active_) return;
    // The write-time adjustment may have stretched the step past maxDeltaT:
    // keep to maxDeltaT. Write times are met below, in whole DEM steps.
    const scalar maxDeltaT =
        runTime.controlDict().getOrDefault<scalar>("maxDeltaT", GREAT);
    scalar dt = min(runTime.deltaTValue(), maxDeltaT);
    // With adjustTimeStep the resolved particles join the Courant number:
    // interFoam's CoNum sees the fluid they have dragged along, not yet the
    // speed of a particle that has just been released or has just hit
    // something (the IB finds their cells once per coupling interval)
    string limit;
    const bool adjust =
        runTime.controlDict().getOrDefault<Switch>("adjustTimeStep", false);
    const scalar vMax = maxParticleSpeed();
    if (adjust && cellSize_ > 0 && vMax > 0)
    {
        const scalar maxCo =
            runTime.controlDict().getOrDefault<scalar>("maxCo", 1);
        const scalar dtP = maxCo*cellSize_/(vMax*couplingInterval_);
        if (dtP < dt)
        {
            dt = dtP;
            limit = "; limited by the particle Courant number: "
                + Foam::name(vMax) + " m/s, maxCo " + Foam::name(maxCo);
        }
    }
    // dt is often a time difference (OpenFOAM's step to the next write time):
    // 41 DEM steps arrive as 40.99999999996, and a floor without a tolerance
    // takes 40, falls short of the write time and halves the step towards it
    // down to one DEM step (seen on particlesIntoWater at 0.24 s)
    scalar n = max(1.0, std::floor(dt/demTimeStep_ + 1e-6));
    const word writeControl =
        runTime.controlDict().getOrDefault<word>("writeControl", "timeStep");
    if (adjust && (writeControl == "adjustableRunTime" || writeControl == "adjustable"))
    {
        // OpenFOAM stretched the step to reach the next write time in whole
        // steps; rounded down to DEM steps it would stop short of it (time
        // directories 0.37999 for 0.38). Count the way there in DEM steps:
        // the fewest CFD steps of at most n DEM steps, all but the last equal.
        const scalar interval = runTime.controlDict().get<scalar>("writeInterval");
        const scalar since = runTime.value() - runTime.startTime().value();
        const label written = label((since + 0.5*demTimeStep_)/interval);
        const scalar toWrite = (written + 1)*interval - since;
        const scalar demSteps = toWrite/demTimeStep_;
        const scalar whole = std::round(demSteps);
        if (whole >= 1 && mag(demSteps - whole) < 1e-6)
        {
            n = std::ceil(whole/std::ceil(whole/n - 1e-9) - 1e-9);
        }
    }
    runTime.setDeltaT(n*demTimeStep_, false);
    Info<< "ekijoka: deltaT = " << runTime.deltaTValue() << " ("
        << label(n) << " DEM steps" << limit.c_str() << ")" << endl;
}


void Foam::ekijoka::demCoupling::evolve(const Time& runTime)
{
    if (!active_) return;
    uncoupledTime_ += runTime.deltaTValue();
    if (runTime.timeIndex() % couplingInterval_ != 0) return;

    const long nSteps = std::lround(uncoupledTime_/demTimeStep_);
    uncoupledTime_ -= nSteps*demTimeStep_;
    {
        stepTimes::scope t(times_, stepTimes::exchange);
        cloud_.clearLoads();
        // in a shaken container the frame's gravity g - a(t), the value the
        // fluid's fvOption sets for this step
        const vector a = frame_.value(runTime.value());
        const vector g = g_ - a;
        if (load_.valid()) load_->addTo(cloud_, owned_, g);
        if (ib_) ib_->addLoads(cloud_);
        if (addedDensity_ > 0 && acceleration_.size() == cloud_.size())
        {
            // LIGGGHTS integrates m + C_V rho V and I + C_V rho V 2/5 r^2
            virtualMassForce_ = vectorField(cloud_.size(), Zero);
            virtualMassTorque_ = vectorField(cloud_.size(), Zero);
            // 2D: no fluid moves out of the plane, so no added mass there
            // either (as the IB's loads: in-plane force, spin about the
            // normal); an out-of-plane acceleration is LIGGGHTS's own
            const particleStencils& plane = ib_->stencils();
            forAll(cloud_.id, i)
            {
                if (!owned_[i]) continue;
                const scalar addedMass =
                    addedDensity_*cloud_.mass(i)/cloud_.density[i];
                virtualMassForce_[i] =
                    plane.inPlane(addedMass*(acceleration_[i] - g));
                virtualMassTorque_[i] = plane.normalPart
                (
                    0.4*addedMass*sqr(cloud_.radius[i])*angularAcceleration_[i]
                );
            }
            cloud_.force += virtualMassForce_;
            cloud_.torque += virtualMassTorque_;
        }
        if (frame_.active())
        {
            // LIGGGHTS's fix gravity stays g; its integrated mass is m + m_V
            frameForce_ = vectorField(cloud_.size(), Zero);
            forAll(cloud_.id, i)
            {
                if (!owned_[i]) continue;
                const scalar m = cloud_.mass(i);
                frameForce_[i] = -(m + addedDensity_*m/cloud_.density[i])*a;
            }
            cloud_.force += frameForce_;
        }
        const std::vector<double> applied = dem_->appliedLoads();
        exchange_->send(cloud_);
        dem_->startWithSentLoads(applied);
    }
    {
        stepTimes::scope t(times_, stepTimes::dem);
        dem_->run(nSteps);
    }
    {
        stepTimes::scope t(times_, stepTimes::exchange);
        couplingTime_ = nSteps*demTimeStep_;
        receive();
        locate(false);
    }
}


void Foam::ekijoka::demCoupling::totalLoads
(
    vectorField& force,
    vectorField& torque
) const
{
    // The output is the load on the particle: without the virtual-mass term
    // and a shaken frame's inertial force,
    // which only compensates LIGGGHTS's heavier mass
    force = cloud_.force;
    if (virtualMassForce_.size() == force.size()) force -= virtualMassForce_;
    if (frameForce_.size() == force.size()) force -= frameForce_;
    torque = cloud_.torque;
    if (virtualMassTorque_.size() == torque.size()) torque -= virtualMassTorque_;
    Pstream::listCombineGather(force, plusEqOp<vector>());
    Pstream::listCombineGather(torque, plusEqOp<vector>());
}


void Foam::ekijoka::demCoupling::checkStep()
{
    if (!active_) return;
    const string why = guards_->checkFluid();
    if (!why.empty())
    {
        fail
        (
            why,
            "reduce deltaT (or maxCo with adjustTimeStep) and restart from the "
            "last good state; light particles need virtualMass (IB)"
        );
    }
    guards_->keep();
    takeState(lastGood_);
    lastGoodCloud_ = cloud_;
}


void Foam::ekijoka::demCoupling::write(const Time& runTime)
{
    if (!active_)
    {
        if (runTime.writeTime()) writeFluidOnlyState(runTime);
        return;
    }
    if (!(runTime.writeTime() || runTime.timeIndex() == 0)) return;
    if (runTime.writeTime())
    {
        takeState(lastGood_);   // the step was checked good before this
        writeState(lastGood_, runTime.timeName(), false);
    }
    vectorField force, torque;
    if (exchange_->local())
    {
        particleCloud all;
        gatherCloud(all, force, torque);
        if (Pstream::master())
        {
            writer_->write(runTime.value(), runTime.timeIndex(), all, force, torque);
        }
        return;
    }
    totalLoads(force, torque);
    if (Pstream::master())
    {
        writer_->write
        (
            runTime.value(), runTime.timeIndex(), cloud_, force, torque
        );
    }
}


void Foam::ekijoka::demCoupling::endStep()
{
    times_.printStep(Info);
    const Time& runTime = mesh_.time();
    progress_.update(Info, runTime.value(), runTime.endTime().value(), runTime.writeTime());
}


void Foam::ekijoka::demCoupling::end()
{
    times_.printTotals(Info);
    if (active_) exchange_->report(Info);
    if (ib_) ib_->printStatistics(Info);
    stepTimes::printResources(Info);
}
