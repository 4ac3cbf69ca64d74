/*---------------------------------------------------------------------------*\
Application
    interIbDemFoam

Description
    interFoam (two incompressible immiscible fluids, VoF) with resolved
    particles computed by LIGGGHTS in the same MPI job.

    Only the coupling is added here. The physics fragments (createFields.H,
    alphaEqn, UEqn.H) are interFoam's own from the v1912 source, found
    through the include path; pEqn.H is shadowed to add the direct forcing
    of the immersed boundary. The scene (constant/sceneProperties) says
    which parts run; without particles the solver is interFoam step for step.

    Each time step: set the step (whole DEM steps) -> couple (send loads, run
    the DEM, receive particles) -> locate the particles' cells (IB) -> PIMPLE
    loop with direct forcing -> particle loads (IB) -> write.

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

        coupling.evolve(runTime);

        if (ib.active())
        {
            ekijoka::stepTimes::scope t(coupling.times(), ekijoka::stepTimes::ib);
            ib.update(rho, U, coupling.gravity());   // g - a(t) when shaken
        }

        {
            ekijoka::stepTimes::scope t(coupling.times(), ekijoka::stepTimes::fluid);
            #include "pimpleLoop.H"
        }

        if (ib.active())
        {
            ekijoka::stepTimes::scope t(coupling.times(), ekijoka::stepTimes::ib);
            // the viscosity over the whole mesh only for a load that reads it
            ib.computeLoads
            (
                rho, U, p,
                ib.needsStress() ? mixture.mu()() : volScalarField::null(),
                g.value()
            );
            Info<< "ekijoka: IB slip " << ib.slip() << " m/s" << endl;
        }

        {
            ekijoka::stepTimes::scope t(coupling.times(), ekijoka::stepTimes::guards);
            coupling.checkStep();   // a broken step stops here, unwritten
        }
        {
            ekijoka::stepTimes::scope t(coupling.times(), ekijoka::stepTimes::output);
            runTime.write();
            coupling.write(runTime);
        }

        runTime.printExecutionTime(Info);
        coupling.endStep();
    }

    coupling.end();
    Info<< "End\n" << endl;

    return 0;
}
