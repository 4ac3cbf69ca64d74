/*---------------------------------------------------------------------------*\
    Ekijoka: explicit advection of a scalar by a fixed velocity
    SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    culAdvectionFoam

Description
    Advects a passive scalar T with a fixed velocity U (flux phi, read or
    fvc::flux(U)) explicitly, the way the CUL scheme (libculSchemes) is meant
    to be used: each step is

        T^{n+1} = T^n - deltaT [fvc::div(phi_s, T) - T^n fvc::div(phi_s)]

    for each sweep s. The scheme div(phi,T) from fvSchemes is used for every
    sweep. The dilatation term T^n div(phi_s) makes each sweep consistent with
    dT/dt + U & grad(T) = 0 when phi_s alone is not divergence-free; taking it
    at T^n in every sweep keeps the integral of T exact to round-off when
    phi is divergence-free (Weymouth & Yue 2010, JCP 229:2853).

    Why sweeps. Summing the 1-D CUL (QUICKEST) face operators over all faces
    has no cross terms, and von Neumann gives growth for oblique flow: 1.0016
    per step at c_x = c_y = 0.1, 1.28 at 0.5. With directionalSplitting
    (default) each sweep takes only the faces whose normal is along one of
    x, y, z, so on a Cartesian (blockMesh box) mesh each sweep is the 1-D
    scheme, stable for c <= 1 per direction, and the step is their product
    (amplification G = G_x G_y G_z, |G| <= 1). This was chosen over cross
    terms (UTOPIA) because it reuses the 1-D scheme unchanged, keeps the
    exact 1-D semi-Lagrangian step, and works the same in 2-D and 3-D and on
    processor and cyclic patches (a processor face belongs to the sweep of
    its normal on both sides). The order alternates (x y z, then z y x) so the
    splitting is second order for variable velocity. A face whose normal is
    not along an axis but carries flux is refused.

    timeIntegration RK3 (Shu-Osher SSP-RK3) is for the Courant-independent
    stock schemes (upwind, linearUpwind) so they can be compared fairly;
    CUL integrates in time itself and needs Euler.

    Per step, postProcessing/advection.dat gets time, min, max, L2 norm
    sqrt(sum T^2 V / sum V) and integral sum T V (17 digits, whole mesh).
    The log ends with the wall time of the time loop alone (no start-up).

Usage
    Fields 0/T and 0/U (0/phi is used if present). In system/fvSchemes
    div(phi,T), e.g. Gauss CUL (controlDict: libs ("libculSchemes.so");).
    In system/fvSolution (optional):
    \verbatim
    advection
    {
        directionalSplitting yes;     // sweeps on a Cartesian mesh
        timeIntegration      Euler;   // Euler | RK3
    }
    \endverbatim

    \table
        Property             | Description               | Type   | Required | Default
        directionalSplitting | one sweep per axis        | Switch | no       | yes
        timeIntegration      | Euler or RK3 (not for CUL) | word  | no       | Euler
    \endtable

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "OFstream.H"
#include "clockTime.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Explicit advection of a scalar T with a fixed velocity U"
        " (directional sweeps for the CUL scheme)"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createFields.H"
    #include "readAdvectionControls.H"
    #include "createSweeps.H"
    #include "createNorms.H"

    Info<< "\nStarting time loop\n" << endl;
    const clockTime loopClock;

    while (runTime.loop())
    {
        #include "advectT.H"
        #include "writeNorms.H"

        runTime.write();
    }

    // The cost of the advection alone, without start-up (for benchmarks)
    Info<< "culAdvectionFoam: time loop wall time " << loopClock.elapsedTime()
        << " s for " << runTime.timeIndex() << " steps" << endl;
    runTime.printExecutionTime(Info);

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
