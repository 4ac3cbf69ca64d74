/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::demOnlyRun

Description
    A grains-only scene (fluid none, particles DEM): LIGGGHTS alone on the
    deck of constant/demProperties, with no mesh and no fluid fields. The
    case's system/controlDict sets the run: from startTime to endTime in
    steps of deltaT (a whole number of the deck's DEM steps), each one
    "run N pre no post no", so the positions are those of LIGGGHTS run
    standalone on the same deck for the same number of steps. Each step
    prints the same time split as the coupled solvers (fluid, exchange and
    IB stay 0) and the progress line.

    The deck is an ordinary LIGGGHTS deck without run commands; its own
    dumps are the output. It needs no coupling fixes (fix couple/cfd is
    refused: nothing is coupled).

    Restart: at each write time of system/controlDict the DEM state goes to
    <time>/uniform/liggghts.restart, then the mark uniform/ekijokaCoupling
    (written last: a time with it is whole), as the coupled solvers write
    them; a run started from a later time (startFrom latestTime, or
    runEkijoka after a kill) reads that restart through the deck's restart
    variables, as a coupled run does (README, Restart).

Usage
    constant/demProperties of a grains-only scene:
    \verbatim
    deck    "DEM/in.liggghts";
    \endverbatim

    | key  | meaning             | type | required | default |
    |------|---------------------|------|----------|---------|
    | deck | LIGGGHTS input deck | file | yes      |         |

    (couplingInterval, exchange, prescribedLoad and immersedBoundary need a
    fluid and are refused.)

SourceFiles
    demOnlyRun.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_demOnlyRun_H
#define ekijoka_demOnlyRun_H

#include "Time.H"
#include "liggghtsDriver.H"
#include "sceneProperties.H"
#include "stepTimes.H"
#include "runProgress.H"

namespace Foam
{
namespace ekijoka
{

class demOnlyRun
{
    // Private data

        const fileName dictFile_;
        fileName deckName_;
        autoPtr<liggghtsDriver> dem_;
        scalar demTimeStep_;
        long stepsPerStep_;    //!< DEM steps per deltaT
        long steps_;           //!< DEM steps run so far
        stepTimes times_;
        runProgress progress_;

public:

    demOnlyRun(const Time& runTime, const sceneProperties& scene);


    // Member functions

        //- After ++runTime: advance the DEM by deltaT
        void evolve(const Time& runTime);

        //- At a write time: the DEM restart and the mark of a whole time
        void write(const Time& runTime);

        //- Print this step's time split and the progress line
        void endStep(const Time& runTime);

        void end();
};

} // End namespace ekijoka
} // End namespace Foam

#endif
