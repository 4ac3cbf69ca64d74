/*---------------------------------------------------------------------------*\
Application
    interIbDemFoam

Description
    interFoam (two incompressible immiscible fluids, VoF) with resolved
    particles computed by LIGGGHTS in the same MPI job.

    Only the coupling is added here. interFoam's own fragments of the v1912
    source (createFields.H, createAlphaFluxes.H, alphaEqn.H, rhofs.H,
    correctPhi.H, alphaCourantNo.H, setDeltaT.H, ...) are found through the
    include path. This folder shadows four of them, each starting with a
    line that says what differs: pEqn.H (the direct forcing of the immersed
    boundary, the densities of densitySmoothing.H, the first pressure guess
    of pressureGuess.H), UEqn.H (densitySmoothing,
    explicit momentum advection, a vofAdvection method's continuity term,
    the solid's viscosity), alphaEqnSubCycle.H (VoF/: a vofAdvection method
    instead of MULES) and alphaControls.H (finiteVolume's
    cfdTools/general/include: the keys such a method needs). With the IB and
    those options off they compute what upstream's do (the alpha fragments
    run upstream's text). pimpleLoop.H is interFoam.C's PIMPLE loop
    unchanged. The scene (constant/sceneProperties) says which parts run;
    without particles the solver is interFoam step for step.

    The coupling is shared with pimpleIbDemFoam (../include):
    createCoupling.H builds it, coupledTimeStep.H is one time step: couple
    (send loads, run the DEM, receive particles) -> locate the particles'
    cells (IB) -> PIMPLE loop with direct forcing -> particle loads (IB)
    -> guards -> write. What the IB takes of this flow is in this folder's
    createIbFields.H and ibLoads.H.

Usage
    interIbDemFoam [-parallel]; constant/sceneProperties declares fluid
    waterAir (sceneProperties.H); with particles DEM, constant/demProperties
    names a LIGGGHTS deck (demCoupling.H).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "dynamicFvMesh.H"
#include "CMULES.H"
#include "EulerDdtScheme.H"
#include "localEulerDdtScheme.H"
#include "CrankNicolsonDdtScheme.H"
#include "subCycle.H"
#include "immiscibleIncompressibleTwoPhaseMixture.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "CorrectPhi.H"
#include "fvcSmooth.H"
#include "demCoupling.H"
#include "splittingLag.H"
#include "inputError.H"
#include "vofAdvection.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "interFoam with resolved particles: LIGGGHTS DEM in the same MPI job"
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
    #include "createAlphaFluxes.H"
    #include "createVofAdvection.H"
    #include "initCorrectPhi.H"
    #include "createUfIfPresent.H"
    #include "createIbFields.H"
    #include "createCoupling.H"

    turbulence->validate();

    if (!LTS)
    {
        #include "CourantNo.H"
        #include "setInitialDeltaT.H"
        coupling.adjustDeltaT(runTime);
    }

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readDyMControls.H"

        if (LTS)
        {
            #include "setRDeltaT.H"
        }
        else
        {
            #include "CourantNo.H"
            #include "alphaCourantNo.H"
            #include "setDeltaT.H"
            coupling.adjustDeltaT(runTime);
        }

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "coupledTimeStep.H"
    }

    coupling.end();
    Info<< "End\n" << endl;

    return 0;
}
