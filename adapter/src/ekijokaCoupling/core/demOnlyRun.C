#include "demOnlyRun.H"
#include "deckFile.H"
#include "IOdictionary.H"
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

    dem_.reset(new liggghtsDriver(deck, caseDir/"log.liggghts"));
    if (dem_->hasCouplingFix())
    {
        inputError
        (
            deckName_, "fix couple/cfd", "a grains-only scene has no fluid to couple to",
            "remove the couple/cfd fixes from the deck (or declare a fluid)"
        );
    }
    dem_->run(0);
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
