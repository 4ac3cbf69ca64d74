/*---------------------------------------------------------------------------*\
Application
    demFoam

Description
    The grains alone: a scene with fluid none and particles DEM
    (constant/sceneProperties) runs LIGGGHTS on the deck of
    constant/demProperties from startTime to endTime of system/controlDict,
    in steps of deltaT, with no mesh and no fluid fields. Prints the active
    parts, each step's time split (fluid, exchange and IB are 0) and the
    progress. The positions are those of LIGGGHTS run standalone on the
    same deck (see demOnlyRun.H). Each write time keeps the DEM state
    (uniform/liggghts.restart), so that a stopped or killed run resumes.

Usage
    demFoam (serial: LIGGGHTS's own MPI decomposition is not used here)

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "sceneProperties.H"
#include "demOnlyRun.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Grains only: LIGGGHTS on the deck of constant/demProperties,"
        " no mesh and no fluid"
    );
    argList::noParallel();

    #include "setRootCase.H"
    #include "createTime.H"

    ekijoka::sceneProperties scene(runTime, "demFoam");
    scene.print(Info);
    ekijoka::demOnlyRun dem(runTime, scene);

    Info<< "\nStarting time loop\n" << endl;

    // no runTime.run(): no function objects (they need a mesh); the time
    // directories hold the DEM restarts only (demOnlyRun::write)
    while (runTime.value() < runTime.endTime().value() - 0.5*runTime.deltaTValue())
    {
        ++runTime;
        Info<< "Time = " << runTime.timeName() << endl;
        dem.evolve(runTime);
        if (runTime.writeTime()) dem.write(runTime);
        dem.endStep(runTime);
    }

    dem.end();
    Info<< "End\n" << endl;

    return 0;
}
