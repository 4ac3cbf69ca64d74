//- interFoam's UEqn.H (v1912) with the density treatment of densitySmoothing.H:
//  with densitySmoothing on, the viscous term takes the smoothed viscosity
//  (plus the sharp rho nut of a turbulence model) and the predictor's
//  pressure, gravity and surface-tension terms the smoothed density; with
//  PIMPLE momentumAdvection explicit the convection is the explicit, bounded
//  CUL step of the velocity in explicitMomentumAdvection.H instead of
//  fvm::div(rhoPhi, U); with a
//  vofAdvection method the continuity-error term is added; with the IB's
//  solidMixture the viscous term takes the solid's viscosity too. With all
//  off (default), it is interFoam's UEqn.H.

    #include "densitySmoothing.H"

    const word momentumAdvection
    (
        pimple.dict().getOrDefault<word>("momentumAdvection", "implicit")
    );
    tmp<fvVectorMatrix> tConvection;
    if (momentumAdvection == "implicit")
    {
        tConvection = fvm::div(rhoPhi, U);
    }
    else if (momentumAdvection == "explicit")
    {
        volVectorField convectionSource
        (
            IOobject("convectionSource", runTime.timeName(), mesh),
            mesh,
            dimensionedVector(rho.dimensions()*U.dimensions()/dimTime, Zero)
        );
        #include "explicitMomentumAdvection.H"
        tConvection = new fvVectorMatrix(U, rho.dimensions()*U.dimensions()*dimVol/dimTime);
        tConvection.ref() += convectionSource;
    }
    else
    {
        ekijoka::inputError
        (
            "system/fvSolution", "PIMPLE.momentumAdvection",
            "unknown value '" + momentumAdvection + "'",
            "use one of: implicit explicit"
        );
    }

    MRF.correctBoundaryVelocity(U);

    tmp<fvVectorMatrix> tViscous;
    if (densitySmoothing == 0 && !ib.solidMixture())
    {
        tViscous = turbulence->divDevRhoReff(rho, U);
    }
    else
    {
        // mu of the smoothed alpha (and of the particles' solid, with
        // solidMixture), plus the turbulent part (rho nut) if any; named as
        // interFoam's term so that fvSchemes entries still apply
        volScalarField muEffP
        (
            "(rho*nuEff)",
            alphaP*rho1*mixture.nuModel1().nu()
          + (scalar(1) - alphaP)*rho2*mixture.nuModel2().nu()
        );
        ib.mixSolidViscosity(muEffP);
        muEffP += rho*turbulence->nut();
        tViscous =
        (
          - fvc::div(muEffP*dev2(T(fvc::grad(U))))
          - fvm::laplacian(muEffP, U)
        );
    }

    // A vofAdvection method's rhoPhi need not be the flux that changed rho
    // (each shipped method's is, to its tolerance; a new method's may not
    // be): interFoam's continuity-error term then keeps
    // the transport of U non-conservative but correct (METHODS.md §3). For
    // the conservative methods it is at the level of the solver tolerance;
    // MULES's rhoPhi is interFoam's own, so it gets no term and stays
    // interFoam bit for bit (test_vof_interibdemfoam.py).
    if (vofAdvector.valid() && vofAdvector->type() != "MULES")
    {
        tConvection.ref() -= fvm::Sp(fvc::ddt(rho) + fvc::div(rhoPhi), U);
    }

    fvVectorMatrix UEqn
    (
        fvm::ddt(rho, U) + tConvection
      + MRF.DDt(rho, U)
      + tViscous
     ==
        fvOptions(rho, U)
    );

    UEqn.relax();

    fvOptions.constrain(UEqn);

    if (pimple.momentumPredictor())
    {
        volVectorField pressureForces
        (
            fvc::reconstruct
            (
                (
                    mixture.surfaceTensionForce()
                  - ghf*fvc::snGrad(rhoG)
                  - fvc::snGrad(p_rgh)
                ) * mesh.magSf()
            )
        );
        if (!sharpDensity)
        {
            pressureForces *= rhoRatio();
        }
        solve(UEqn == pressureForces);

        fvOptions.correct(U);
    }
