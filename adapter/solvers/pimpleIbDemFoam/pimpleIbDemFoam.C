/*---------------------------------------------------------------------------*\
Application
    pimpleIbDemFoam

Description
    pimpleFoam (one incompressible fluid, no volume fraction) with resolved
    particles computed by LIGGGHTS in the same MPI job: the single-phase
    member of the family, for a scene with fluid singlePhase
    (constant/sceneProperties).

    Only the coupling is added here. createFields.H and UEqn.H are
    pimpleFoam's own from the v1912 source, found through the include path;
    pEqn.H is shadowed to add the direct forcing of the immersed boundary.
    Without particles the solver is pimpleFoam step for step.

    The fluid equations are kinematic (p is p/rho, no gravity: it is in the
    pressure); the immersed boundary works in force densities, so it gets
    rAU/rho and the fluid density rho of transportProperties, and the loads
    carry the buoyancy -rho V g (createIbFields.H).

    The coupling is shared with interIbDemFoam (../include):
    createCoupling.H builds it, coupledTimeStep.H is one time step: couple
    -> locate the particles' cells (IB) -> PIMPLE loop with direct forcing
    -> particle loads (IB, this folder's ibLoads.H) -> guards -> write.

Usage
    pimpleIbDemFoam [-parallel]; constant/sceneProperties declares fluid
    singlePhase (sceneProperties.H); with coupling immersedBoundary,
    constant/transportProperties also gives rho (kg/m^3).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "dynamicFvMesh.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "CorrectPhi.H"
#include "fvOptions.H"
#include "demCoupling.H"
#include "splittingLag.H"
#include "dictionaryChecks.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "pimpleFoam with resolved particles: LIGGGHTS DEM in the same MPI job"
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createDynamicFvMesh.H"
    #include "createScene.H"
    #include "initContinuityErrs.H"
    #include "createDyMControls.H"
    #include "createFields.H"
    #include "createUfIfPresent.H"
    #include "createIbFields.H"
    #include "createCoupling.H"
    #include "CourantNo.H"
    #include "setInitialDeltaT.H"
    coupling.adjustDeltaT(runTime);

    turbulence->validate();

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readDyMControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"
        coupling.adjustDeltaT(runTime);

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "coupledTimeStep.H"
    }

    coupling.end();
    Info<< "End\n" << endl;

    return 0;
}
