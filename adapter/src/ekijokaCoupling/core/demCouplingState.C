// demCoupling: the state written at write times, read on a restart, and the
// last good state written when the run is stopped (see demCoupling.H)

#include "demCoupling.H"
#include "dictionaryChecks.H"
#include "restartMark.H"
#include "OFstream.H"
#include "IFstream.H"
#include "OSspecific.H"
#include <cstdio>

namespace
{

// LIGGGHTS per-atom arrays (3 per atom, by tag) as vector fields and back
Foam::vectorField toField(const std::vector<double>& a)
{
    Foam::vectorField f(a.size()/3);
    forAll(f, i) f[i] = Foam::vector(a[3*i], a[3*i + 1], a[3*i + 2]);
    return f;
}

std::vector<double> fromField(const Foam::vectorField& f)
{
    std::vector<double> a(3*f.size());
    forAll(f, i)
    {
        for (int d = 0; d < 3; ++d) a[3*i + d] = f[i][d];
    }
    return a;
}

//- Every rank's list, on every rank (collective)
template<class Container>
Foam::List<Container> gatherAll(const Container& mine)
{
    Foam::List<Container> all(Foam::Pstream::nProcs());
    all[Foam::Pstream::myProcNo()] = mine;
    Foam::Pstream::gatherList(all);
    Foam::Pstream::scatterList(all);
    return all;
}

Foam::List<Foam::labelList> allRanks(const Foam::labelList& mine)
{
    return gatherAll(mine);
}

Foam::List<Foam::labelList> allRanks(const std::vector<int>& mine)
{
    return gatherAll(Foam::labelList(mine.begin(), mine.end()));
}

Foam::List<Foam::scalarField> allRanks(const std::vector<double>& mine)
{
    Foam::scalarField f(mine.size());
    forAll(f, i) f[i] = mine[i];
    return gatherAll(f);
}

std::vector<double> toStd(const Foam::scalarField& f)
{
    return std::vector<double>(f.begin(), f.end());
}

} // End anonymous namespace


Foam::fileName Foam::ekijoka::demCoupling::restartDir(const word& timeName) const
{
    // the master's time directory (processor0 in a parallel run): LIGGGHTS
    // writes one restart file from its rank 0
    fileName dir = mesh_.time().path()/timeName/"uniform";
    Pstream::scatter(dir);
    return dir;
}


Foam::fileName Foam::ekijoka::demCoupling::findRestart() const
{
    const Time& t = mesh_.time();
    if (t.timeIndex() == 0 && t.value() == t.startTime().value() && t.value() == 0)
    {
        return fileName::null;
    }
    const fileName file = restartDir(t.timeName())/demRestartName();
    bool found = Pstream::master() && isFile(file);
    Pstream::scatter(found);
    if (!found && fluidAloneAt(t.timeName()))
    {
        // the fluid ran alone up to here (a tank filled and settled first):
        // the deck's particles start afresh under the fluid as it stands
        Info<< "ekijoka: t = " << t.timeName() << " was written without "
            << "particles (particles none): the deck's particles start there"
            << endl;
        return fileName::null;
    }
    if (!found)
    {
        inputError
        (
            "system/controlDict", "startFrom",
            "the start time " + t.timeName() + " has no LIGGGHTS restart ("
          + t.timeName() + "/uniform/" + demRestartName() + "): the "
            "particles would start afresh under a fluid at t = "
          + t.timeName(),
            "start from a time written by interIbDemFoam (startFrom latestTime) "
            "or from 0"
        );
    }
    return file;
}


bool Foam::ekijoka::demCoupling::fluidAloneAt(const word& timeName) const
{
    // writeFluidOnlyState's mark: "particles none" in uniform/ekijokaCoupling
    const fileName file = mesh_.time().path()/timeName/"uniform"/restartMarkName();
    bool alone = false;
    if (Pstream::master() && isFile(file))
    {
        IFstream is(file);
        const dictionary d(is);
        alone = d.getOrDefault<word>("particles", word::null) == "none";
    }
    Pstream::scatter(alone);
    return alone;
}


void Foam::ekijoka::demCoupling::takeState(snapshot& s) const
{
    s.time = mesh_.time().value();
    s.timeIndex = mesh_.time().timeIndex();
    s.uncoupledTime = uncoupledTime_;
    s.couplingTime = couplingTime_;
    s.maxVelocity = guards_.valid() ? guards_->maxVelocity() : 0;
    s.ids = cloud_.id;
    s.acceleration = acceleration_;
    s.angularAcceleration = angularAcceleration_;
    s.virtualMassForce = virtualMassForce_;
    s.virtualMassTorque = virtualMassTorque_;
    // Between coupling steps the DEM has not moved: keep its arrays
    const long step = dem_->step();
    if (exchange_->local())
    {
        // this rank's atoms only, copied where they live (no communication)
        if (step != s.demStep || s.demIds.size() != dem_->localTags().size())
        {
            s.demStep = step;
            s.demIds = dem_->localTags();
            s.demForce = dem_->local("f");
            s.demTorque = dem_->local("torque");
            s.demPosition = dem_->local("x");
            s.demVelocity = dem_->local("v");
            s.demOmega = dem_->local("omega");
            s.demFixState = dem_->fixState();
        }
    }
    else if
    (
        step != s.demStep || s.demPosition.size() != 3*size_t(dem_->maxTag())
    )
    {
        s.demStep = step;
        s.demForce = dem_->gather("f");
        s.demTorque = dem_->gather("torque");
        s.demPosition = dem_->gather("x");
        s.demVelocity = dem_->gather("v");
        s.demOmega = dem_->gather("omega");
        couplingTraffic::add(5*sizeof(double)*s.demOmega.size());
        // this rank's atoms only (a rewind gathers it)
        s.demFixState = dem_->fixState();
    }
    if (ib_) ib_->saveState(s.ib);
}


void Foam::ekijoka::demCoupling::rewindFixState(const snapshot& state)
{
    // every rank's atoms to every rank (a particle may have changed rank in
    // LIGGGHTS since the good step): each sets those it holds now
    const List<scalarField> all(allRanks(state.demFixState));
    bool set = true;
    forAll(all, proci)
    {
        set = dem_->setFixState(toStd(all[proci])) && set;
    }
    if (!set)
    {
        WarningInFunction
            << "the deck's fixes changed since the last good step: its LIGGGHTS"
            << " restart keeps the contact history of the broken step" << endl;
    }
}


void Foam::ekijoka::demCoupling::writeState
(
    const snapshot& state,
    const word& timeName,
    const bool rewind
)
{
    const fileName dir = restartDir(timeName);
    if (Pstream::master()) mkDir(dir);
    if (rewind && exchange_->local())
    {
        // every rank's atoms to every rank (a particle may have changed rank
        // in LIGGGHTS since): each sets those it holds now
        const List<labelList> ids(allRanks(state.demIds));
        const List<scalarField> x(allRanks(state.demPosition));
        const List<scalarField> v(allRanks(state.demVelocity));
        const List<scalarField> w(allRanks(state.demOmega));
        forAll(ids, proci)
        {
            const std::vector<int> tags(ids[proci].begin(), ids[proci].end());
            dem_->setLocal("x", tags, toStd(x[proci]));
            dem_->setLocal("v", tags, toStd(v[proci]));
            dem_->setLocal("omega", tags, toStd(w[proci]));
        }
        dem_->command("reset_timestep " + std::to_string(state.demStep));
        rewindFixState(state);
    }
    else if (rewind && state.demPosition.size() == 3*size_t(dem_->maxTag()))
    {
        dem_->scatter("x", state.demPosition);
        dem_->scatter("v", state.demVelocity);
        dem_->scatter("omega", state.demOmega);
        dem_->command("reset_timestep " + std::to_string(state.demStep));
        rewindFixState(state);
    }
    dem_->writeRestart(dir/demRestartName());

    // every rank its own share (processorN/<time>/uniform), last
    const fileName mine = mesh_.time().path()/timeName/"uniform";
    writeRestartMark(mine, [&](OFstream& os)
    {
        os.writeEntry("time", state.time);
        os.writeEntry("timeIndex", state.timeIndex);
        os.writeEntry("demStep", label(state.demStep));
        os.writeEntry("uncoupledTime", state.uncoupledTime);
        os.writeEntry("couplingTime", state.couplingTime);
        os.writeEntry("maxVelocity", state.maxVelocity);
        os.writeEntry("ids", state.ids);
        os.writeEntry("acceleration", state.acceleration);
        os.writeEntry("angularAcceleration", state.angularAcceleration);
        os.writeEntry("virtualMassForce", state.virtualMassForce);
        os.writeEntry("virtualMassTorque", state.virtualMassTorque);
        os.writeEntry("demForce", toField(state.demForce));
        os.writeEntry("demTorque", toField(state.demTorque));
        os.writeEntry("demPosition", toField(state.demPosition));
        os.writeEntry("demVelocity", toField(state.demVelocity));
        os.writeEntry("demOmega", toField(state.demOmega));
        if (exchange_->local())
        {
            os.writeEntry
            (
                "demIds", labelList(state.demIds.begin(), state.demIds.end())
            );
        }
        if (ib_ && ib_->active()) state.ib.write(os);
    });
}


void Foam::ekijoka::demCoupling::writeFluidOnlyState(const Time& runTime) const
{
    // no particles, so nothing to restore: only the mark that the fluid
    // fields before it were written whole (a killed run resumes from it)
    writeRestartMark(runTime.timePath()/"uniform", [&](OFstream& os)
    {
        os.writeEntry("particles", word("none"));
        os.writeEntry("time", runTime.value());
        os.writeEntry("timeIndex", runTime.timeIndex());
    });
}


void Foam::ekijoka::demCoupling::restoreState()
{
    const Time& t = mesh_.time();
    const fileName file = t.path()/t.timeName()/"uniform"/restartMarkName();
    if (!isFile(file))
    {
        inputErrorLocal
        (
            file, "", "missing: the coupling state belongs with the LIGGGHTS restart",
            "restart from a time written by interIbDemFoam, with its uniform/ folder"
        );
    }
    IFstream is(file);
    restartState_.reset(new dictionary(is));
    const dictionary& d = restartState_();
    // exchange local: the particles of this rank (matched by tag in attach)
    restoredIds_ = d.get<labelList>("ids");
    if (!exchange_->local() && restoredIds_ != cloud_.id)
    {
        inputError
        (
            file, "ids", "the particles of the coupling state are not those of "
            "the LIGGGHTS restart",
            "restart from a time written by interIbDemFoam in one piece"
        );
    }
    uncoupledTime_ = d.get<scalar>("uncoupledTime");
    couplingTime_ = d.get<scalar>("couplingTime");
    acceleration_ = d.get<vectorField>("acceleration");
    angularAcceleration_ = d.get<vectorField>("angularAcceleration");
    virtualMassForce_ = d.get<vectorField>("virtualMassForce");
    virtualMassTorque_ = d.get<vectorField>("virtualMassTorque");
    // The unstopped run would start its next DEM run ("pre no") with the
    // forces of its last DEM step (contacts with their half-step velocities,
    // last loads); the set-up run recomputes them from the restart, so put
    // those back.
    dem_->setUp();
    if (exchange_->local())
    {
        // each rank wrote its atoms; LIGGGHTS may hold them elsewhere now
        const List<labelList> ids(allRanks(d.get<labelList>("demIds")));
        const List<scalarField> f(allRanks(fromField(d.get<vectorField>("demForce"))));
        const List<scalarField> T
        (
            allRanks(fromField(d.get<vectorField>("demTorque")))
        );
        forAll(ids, proci)
        {
            const std::vector<int> tags(ids[proci].begin(), ids[proci].end());
            dem_->setLocal("f", tags, toStd(f[proci]));
            dem_->setLocal("torque", tags, toStd(T[proci]));
        }
    }
    else
    {
        dem_->scatter("f", fromField(d.get<vectorField>("demForce")));
        dem_->scatter("torque", fromField(d.get<vectorField>("demTorque")));
    }
    Info<< "ekijoka: restart from t = " << t.timeName() << " (" << restartFile_
        << ", DEM step " << dem_->step() << ")" << endl;
}


void Foam::ekijoka::demCoupling::fail(const string& why, const string& fix)
{
    const Time& t = mesh_.time();
    const word good = guards_.valid() ? guards_->goodTimeName() : t.timeName();
    if (guards_.valid())
    {
        guards_->writeGood();
        writeState(lastGood_, good, true);
    }
    if (Pstream::master())
    {
        std::fprintf
        (
            stderr,
            "ekijoka: error: run stopped at step %ld (t = %s s): %s; last good "
            "state (step %ld, t = %s s: fluid fields, uniform/liggghts.restart, "
            "uniform/ekijokaCoupling) written to %s/; fix: %s, then resume from "
            "it (the case's ./Allrun again, or startFrom latestTime)\n",
            long(t.timeIndex()), t.timeName().c_str(), why.c_str(),
            long(guards_.valid() ? guards_->goodIndex() : t.timeIndex()),
            good.c_str(), good.c_str(), fix.c_str()
        );
    }
    exitAll(1);
}
