//- Differs from upstream (VoF/alphaEqnSubCycle.H, v1912): with a
//  vofAdvection method (createVofAdvection.H) the method advects alpha1 in
//  each sub-cycle and gives rhoPhi; without one, upstream's text runs.
if (!vofAdvector.valid())
{
    #include "VoF/alphaEqnSubCycle.H"
}
else
{
    // More than one PIMPLE iteration: advect from the step's start each time
    // (as interIsoFoam does), not from the previous iteration's result
    if (pimple.nCorrPIMPLE() > 1)
    {
        if (pimple.firstIter())
        {
            alpha1.storePrevIter();
        }
        else
        {
            alpha1 = alpha1.prevIter();
        }
    }

    #include "rhofs.H"

    if (nAlphaSubCycles > 1)
    {
        const dimensionedScalar totalDeltaT = runTime.deltaT();
        surfaceScalarField rhoPhiSum
        (
            IOobject("rhoPhiSum", runTime.timeName(), mesh),
            mesh,
            dimensionedScalar(rhoPhi.dimensions(), Zero)
        );

        for
        (
            subCycle<volScalarField> alphaSubCycle(alpha1, nAlphaSubCycles);
            !(++alphaSubCycle).end();
        )
        {
            vofAdvector->advect();
            rhoPhiSum +=
                (runTime.deltaT()/totalDeltaT)*vofAdvector->rhoPhi(rho1f, rho2f);
        }

        rhoPhi = rhoPhiSum;
    }
    else
    {
        vofAdvector->advect();
        rhoPhi = vofAdvector->rhoPhi(rho1f, rho2f);
    }

    alpha2 = 1.0 - alpha1;
    mixture.correct();

    Info<< "Phase-1 volume fraction = "
        << alpha1.weightedAverage(mesh.Vsc()).value()
        << "  Min(" << alpha1.name() << ") = " << min(alpha1).value()
        << "  Max(" << alpha1.name() << ") = " << max(alpha1).value()
        << endl;
    {
        // The volume to 17 digits: its drift is what a method is judged by
        const label precision = Info().precision(17);
        Info<< "vofAdvection: phase-1 volume " << vofAdvector->volume() << endl;
        Info().precision(precision);
    }

    rho == alpha1*rho1 + alpha2*rho2;
}
