/*---------------------------------------------------------------------------*\
    Ekijoka: volume-fraction advection with a prescribed velocity
    SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    vofAdvectionFoam

Description
    Advects the volume fraction alpha.water with a prescribed, exactly
    divergence-free velocity by the vofAdvection method named in
    system/fvSolution (MULES, isoAdvector, CUL, CULtangent): the solver of
    the Zalesak and Rider-Kothe benchmarks (ekijoka bench-vof).

    The face flux comes from a stream function psi(x, y, t) of a 2-D flow
    in the x-y plane: by Stokes' theorem the flux through a face is the
    circulation of (0, 0, psi) round its edges, sum psi dz, so the discrete
    divergence is zero to round-off on any mesh. U (for isoAdvector) is the
    exact velocity (dpsi/dy, -dpsi/dx, 0) at the cell and boundary-face
    centres. A time-dependent flow is taken at the middle of each step.

    Per step, postProcessing/vof.dat gets time, the phase-1 volume, min and
    max alpha (17 digits). The log ends with the wall time of the time loop
    alone (no start-up).

Usage
    0/alpha.water; system/fvSolution:
    \verbatim
    solvers { "alpha.water.*" { method CUL; nAlphaSubCycles 1; } }
    prescribedVelocity
    {
        type    rotation;       // rotation | singleVortex
        origin  (0.5 0.5 0);    // rotation: centre
        omega   6.283185307;    // rotation: rad/s, anticlockwise about z
        radius  0.5;            // rotation: at rest beyond (default: none)
        period  8;              // singleVortex: reversal period T
    }
    \endverbatim
    rotation: psi = -omega/2 min(|x - origin|, radius)^2: solid-body rotation
    inside the radius, at rest beyond it, so that with radius 0.5 about the
    centre of the unit square no flux crosses its walls (a closed box).
    singleVortex (LeVeque 1996, Rider & Kothe 1998) on the unit square:
    psi = sin^2(pi x) sin^2(pi y) cos(pi t/T)/pi.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "OFstream.H"
#include "clockTime.H"
#include "subCycle.H"
#include "vofAdvection.H"
#include "streamFunction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Volume-fraction advection with a prescribed velocity"
        " (vofAdvection methods)"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createFields.H"

    Info<< "\nStarting time loop\n" << endl;
    const clockTime loopClock;

    while (runTime.loop())
    {
        // Velocity at the middle of the step
        flow.set(runTime.value() - 0.5*runTime.deltaTValue(), U, phi);

        if (nAlphaSubCycles > 1)
        {
            for
            (
                subCycle<volScalarField> alphaSubCycle(alpha1, nAlphaSubCycles);
                !(++alphaSubCycle).end();
            )
            {
                advector->advect();
            }
        }
        else
        {
            advector->advect();
        }

        #include "writeVolume.H"
        runTime.write();
    }

    // The cost of the advection alone, without start-up (for benchmarks)
    Info<< "vofAdvectionFoam: time loop wall time " << loopClock.elapsedTime()
        << " s for " << runTime.timeIndex() << " steps" << endl;
    runTime.printExecutionTime(Info);
    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
