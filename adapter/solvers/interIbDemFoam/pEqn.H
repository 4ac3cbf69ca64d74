//- interFoam's pEqn.H (v1912) with direct forcing: the IB force density
//  enters HbyA, so that the pressure equation sees it, and after each
//  velocity correction the forcing is corrected toward the no-slip target.
//  The pressure, gravity and surface-tension terms divide by rhoP, the
//  density of densitySmoothing.H (rho unless PIMPLE densitySmoothing is on):
//  their 1/A is rAUp = rAU rho/rhoP, while HbyA keeps the sharp rAU; the
//  weight is that of rhoG, rhoP without the particles' solid.
{
    if (correctPhi)
    {
        rAU.ref() = 1.0/UEqn.A();
    }
    else
    {
        rAU = 1.0/UEqn.A();
    }

    tmp<volScalarField> trAUp(rAU());
    if (!sharpDensity)
    {
        trAUp = volScalarField::New("rAUp", rhoRatio()*rAU());
    }
    const volScalarField& rAUp = trAUp();
    surfaceScalarField rAUf("rAUf", fvc::interpolate(rAUp, "interpolate(rAU)"));
    volVectorField HbyA(constrainHbyA(rAU()*UEqn.H(), U, p_rgh));
    if (ib.active())
    {
        ekijoka::stepTimes::scope tIb(coupling.times(), ekijoka::stepTimes::ib);
        splitLag.addTo
        (
            HbyA, rAU(), UEqn,
            pimple.firstIter() && pimple.corrPISO() == 1,
            pimple.finalIter() && pimple.corrPISO() == pimple.nCorrPISO()
        );
        ib.addForcing(HbyA, rAU());
    }
    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA)
      + MRF.zeroFilter(fvc::interpolate(rho*rAU())*fvc::ddtCorr(U, phi, Uf))
    );
    MRF.makeRelative(phiHbyA);

    if (p_rgh.needReference())
    {
        fvc::makeRelative(phiHbyA, U);
        adjustPhi(phiHbyA, U, p_rgh);
        fvc::makeAbsolute(phiHbyA, U);
    }

    surfaceScalarField phig
    (
        (
            mixture.surfaceTensionForce()
          - ghf*fvc::snGrad(rhoG)
        )*rAUf*mesh.magSf()
    );

    phiHbyA += phig;

    // Update the pressure BCs to ensure flux consistency
    constrainPressure(p_rgh, U, phiHbyA, rAUf, MRF);

    if (pimple.firstIter() && pimple.corrPISO() == 1)
    {
        volScalarField& pGuessed = p_rgh;
        #include "pressureGuess.H"
    }

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix p_rghEqn
        (
            fvm::laplacian(rAUf, p_rgh) == fvc::div(phiHbyA)
        );

        p_rghEqn.setReference(pRefCell, getRefCellValue(p_rgh, pRefCell));

        p_rghEqn.solve(mesh.solver(p_rgh.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - p_rghEqn.flux();

            p_rgh.relax();

            U = HbyA + rAUp*fvc::reconstruct((phig - p_rghEqn.flux())/rAUf);
            U.correctBoundaryConditions();
            fvOptions.correct(U);
            if (ib.active())
            {
                ekijoka::stepTimes::scope tIb(coupling.times(), ekijoka::stepTimes::ib);
                ib.correct(U, rAU(), pimple.finalInnerIter());
                splitLag.update(UEqn);
            }
        }
    }

    #include "continuityErrs.H"

    // Correct Uf if the mesh is moving
    fvc::correctUf(Uf, U, phi);

    // Make the fluxes relative to the mesh motion
    fvc::makeRelative(phi, U);

    p == p_rgh + rhoG*gh;

    if (p_rgh.needReference())
    {
        p += dimensionedScalar
        (
            "p",
            p.dimensions(),
            pRefValue - getRefCellValue(p, pRefCell)
        );
        p_rgh = p - rhoG*gh;
    }

    if (!correctPhi)
    {
        rAU.clear();
    }
}
