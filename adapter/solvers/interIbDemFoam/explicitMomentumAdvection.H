//- The seed's explicit momentum advection (PIMPLE { momentumAdvection explicit; }):
//  one forward-Euler step of rho U with the fvSchemes div(rhoPhi,U) scheme
//  (meant for CUL, whose face formula assumes exactly this step), in
//  directional sweeps, because the unsplit sum of 1-D CUL face operators grows
//  (1.28 per step at Courant 0.5 per direction on a diagonal). Each sweep s
//  uses the faces normal to one axis:
//      M_s   = M_s-1   - dt [div(rhoPhi_s U_f) - rho^n U^n div(phi_s)]
//      rho_s = rho_s-1 - dt [div(rhoPhi_s)     - rho^n     div(phi_s)]
//      U_s   = M_s/rho_s
//  The dilatation terms sum to rho^n U^n div(phi) = 0 over the sweeps, so the
//  step is conservative and uses the alpha step's rhoPhi (consistent mass and
//  momentum at density ratio 1000), and rho_s stays positive when a sweep's
//  partial flux diverges. Sweep order alternates each time step. Gives
//  convectionSource = (rho^n U^n - M_last)/dt for UEqn.H. Cartesian meshes only.

{
    const word ddtName(mesh.ddtScheme("ddt(rho,U)")[0].wordToken());
    if (ddtName != "Euler")
    {
        ekijoka::inputError
        (
            "system/fvSchemes", "ddtSchemes",
            "momentumAdvection explicit is a forward-Euler step, found " + ddtName,
            "use 'default Euler;' or set PIMPLE.momentumAdvection implicit"
        );
    }

    const scalar dt = runTime.deltaTValue();
    const volScalarField& rho0 = rho.oldTime();
    const volVectorField& U0 = U.oldTime();
    const vectorField M0(rho0.primitiveField()*U0.primitiveField());

    volVectorField Us("Us", U0);
    scalarField rhoS(rho0.primitiveField());
    vectorField MS(M0);

    const surfaceVectorField nf(mesh.Sf()/mesh.magSf());
    DynamicList<direction> axes;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (mesh.solutionD()[d] == 1)
        {
            axes.append(d);
        }
    }
    const bool forward = runTime.timeIndex() % 2 == 1;
    surfaceScalarField covered(0*mag(nf));

    forAll(axes, k)
    {
        const direction d = axes[forward ? k : axes.size() - 1 - k];
        // a Cartesian face normal is along an axis up to round-off
        const surfaceScalarField along(pos0(mag(nf.component(d)) - (1 - 1e-6)));
        covered += along;
        const surfaceScalarField rhoPhiS("rhoPhi", rhoPhi*along);
        const scalarField divPhi(fvc::surfaceIntegrate(phi*along)().primitiveField());

        MS -= dt*(fvc::div(rhoPhiS, Us, "div(rhoPhi,U)")().primitiveField() - M0*divPhi);
        rhoS -= dt*(fvc::surfaceIntegrate(rhoPhiS)().primitiveField()
          - rho0.primitiveField()*divPhi);
        Us.primitiveFieldRef() = MS/rhoS;
        Us.correctBoundaryConditions();
    }

    bool unaligned = false;
    forAll(rhoPhi, facei)
    {
        unaligned = unaligned || (covered[facei] < 0.5 && rhoPhi[facei] != 0);
    }
    if (returnReduce(unaligned, orOp<bool>()))
    {
        ekijoka::inputError
        (
            "system/fvSolution", "PIMPLE.momentumAdvection",
            "explicit needs a Cartesian (blockMesh box) mesh: a face with flux"
            " has a normal along no axis",
            "use a blockMesh box mesh or set momentumAdvection implicit"
        );
    }

    convectionSource.primitiveFieldRef() = (M0 - MS)/dt;
}
