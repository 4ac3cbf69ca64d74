#include "demOnlyRun.H"
#include "deckFile.H"
#include "restartMark.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "IFstream.H"
#include <algorithm>
#include <cmath>

Foam::ekijoka::demOnlyRun::demOnlyRun
(
    const Time& runTime,
    const sceneProperties& scene
)
:
    dictFile_("constant/demProperties"),
    demTimeStep_(0),
    stepsPerStep_(0),
    steps_(0),
    progress_(runTime.value())
{
    const IOdictionary dict
    (
        IOobject
        (
            "demProperties", runTime.constant(), runTime,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    for (const entry& e : dict)
    {
        if (e.keyword() != "deck")
        {
            inputError
            (
                dictFile_, e.keyword(), "needs a fluid; this scene is grains only "
                "(fluid none)", "remove " + e.keyword() + ", or declare a fluid in "
              + scene.dictFile()
            );
        }
    }
    const fileName caseDir = runTime.globalPath();
    const fileName deck = readDeck(dict, dictFile_, caseDir, deckName_);

    // a start after 0 continues a run that wrote its DEM state there
    fileName restart;
    if (runTime.startTime().value() > 0)
    {
        restart = runTime.timePath()/"uniform"/demRestartName();
        if (!isFile(restart))
        {
            inputError
            (
                "system/controlDict", "startFrom",
                "the start time " + runTime.timeName() + " has no LIGGGHTS "
                "restart (" + runTime.timeName() + "/uniform/"
              + demRestartName() + ")",
                "start from a time demFoam wrote (startFrom latestTime) or from 0"
            );
        }
    }
    dem_.reset(new liggghtsDriver(deck, caseDir/"log.liggghts", restart));
    checkDeckReadsRestart(deckName_, restart, dem_->step());
    if (restart.size())
    {
        Info<< "ekijoka: restart from t = " << runTime.timeName() << " ("
            << restart << ")" << endl;
    }
    if (dem_->hasCouplingFix())
    {
        inputError
        (
            deckName_, "fix couple/cfd", "a grains-only scene has no fluid to couple to",
            "remove the couple/cfd fixes from the deck (or declare a fluid)"
        );
    }
    dem_->run(0);
    if (restart.size())
    {
        // the set-up recomputed the forces from the restart, without the
        // last step's tangential-history update: put back those the stopped
        // run would have started its next step with (a pile of grains is
        // chaotic, and that difference grew to 0.2 m/s in 0.05 s)
        dem_->setUp();
        IFstream is(runTime.timePath()/"uniform"/restartMarkName());
        const dictionary state(is);
        for (const char* name : {"f", "torque"})
        {
            const scalarList values(state.get<scalarList>(word(std::string("dem_") + name)));
            dem_->scatter(name, std::vector<double>(values.begin(), values.end()));
        }
    }
    demTimeStep_ = dem_->timeStep();
    scene.checkDeckGravity(dem_(), deckName_);

    const scalar dt = runTime.deltaTValue();
    const scalar n = dt/demTimeStep_;
    if (n < 0.5 || mag(n - std::round(n)) > 1e-6*n)
    {
        inputError
        (
            "system/controlDict", "deltaT",
            "deltaT " + Foam::name(dt) + " is not a whole multiple of the DEM "
            "time step " + Foam::name(demTimeStep_) + " (timestep in " + deckName_ + ")",
            "set deltaT " + Foam::name(max(1.0, std::round(n))*demTimeStep_)
          + " (a report step: any whole number of DEM steps)"
        );
    }
    stepsPerStep_ = std::lround(n);

    Info<< "ekijoka: active parts: fluid off, DEM LIGGGHTS (" << deckName_.name()
        << ", " << dem_->nParticles() << " particles, dt " << demTimeStep_
        << " s, " << stepsPerStep_ << " DEM steps per deltaT), exchange off, "
        << "prescribed load none, IB off" << endl;
}


void Foam::ekijoka::demOnlyRun::evolve(const Time& runTime)
{
    // The last step may be shorter (endTime not a whole number of deltaT):
    // run the DEM up to the step nearest runTime, never past it
    const long target = std::lround
    (
        (runTime.value() - runTime.startTime().value())/demTimeStep_
    );
    const long n = std::max(target - steps_, 0L);
    stepTimes::scope t(times_, stepTimes::dem);
    if (n > 0) dem_->run(n);
    steps_ += n;
}


void Foam::ekijoka::demOnlyRun::write(const Time& runTime)
{
    stepTimes::scope t(times_, stepTimes::output);
    const fileName dir = runTime.timePath()/"uniform";
    mkDir(dir);
    dem_->writeRestart(dir/demRestartName());
    // the mark last (scripts/caseFunctions: resumeTime)
    writeRestartMark(dir, [&](OFstream& os)
    {
        os.writeEntry("time", runTime.value());
        os.writeEntry("particles", word("DEM"));
        os.writeEntry("fluid", word("none"));
        // the forces the next step starts with, 3 per tag from 1
        for (const char* name : {"f", "torque"})
        {
            const std::vector<double> values = dem_->gather(name);
            os.writeEntry(word(std::string("dem_") + name), scalarList(values.begin(), values.end()));
        }
    });
}


void Foam::ekijoka::demOnlyRun::endStep(const Time& runTime)
{
    times_.printStep(Info);
    progress_.update(Info, runTime.value(), runTime.endTime().value(), runTime.writeTime());
}


void Foam::ekijoka::demOnlyRun::end()
{
    Info<< "ekijoka: DEM ran " << steps_ << " steps (" << steps_*demTimeStep_
        << " s)" << endl;
    times_.printTotals(Info);
}
