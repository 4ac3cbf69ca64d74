//- The fluxes of the sweeps: phi on the faces normal to x, y, z (solved
//  directions only), or phi itself without directionalSplitting

PtrList<surfaceScalarField> sweepFluxes;

if (!directionalSplitting)
{
    sweepFluxes.append(new surfaceScalarField("phiAll", phi));
}
else
{
    // A Cartesian face normal is along an axis up to round-off
    const scalar alignTol = 1e-6;
    const surfaceVectorField nf(mesh.Sf()/mesh.magSf());
    surfaceScalarField covered
    (
        IOobject("covered", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimless, Zero)
    );
    const char* axisNames = "xyz";

    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (mesh.solutionD()[d] != 1)
        {
            continue;  // empty direction: no flux
        }
        const surfaceScalarField along
        (
            pos0(mag(nf.component(d)) - (1 - alignTol))
        );
        covered += along;
        sweepFluxes.append
        (
            new surfaceScalarField(word("phi") + axisNames[d], phi*along)
        );
    }

    // Every face that carries flux must belong to one sweep
    label unaligned = -1;
    forAll(phi, facei)
    {
        if (covered[facei] < 0.5 && phi[facei] != 0)
        {
            unaligned = facei;
            break;
        }
    }
    if (returnReduce(unaligned >= 0, orOp<bool>()))
    {
        FatalErrorInFunction
            << "directionalSplitting: a face with flux has a normal along no axis"
            << (unaligned >= 0 ? " (face centre " : "")
            << (unaligned >= 0 ? mesh.Cf()[unaligned] : vector::zero)
            << "); fix: use a Cartesian (blockMesh box) mesh, or set"
            << " directionalSplitting off in fvSolution advection (CUL is then"
            << " unstable for oblique flow)" << exit(FatalError);
    }
}

// Largest face Courant number of each sweep (as the CUL scheme computes it)
forAll(sweepFluxes, s)
{
    const scalar Co = gMax
    (
        (runTime.deltaT()*mesh.nonOrthDeltaCoeffs()*mag(sweepFluxes[s])
        /mesh.magSf())().primitiveField()
    );
    Info<< "culAdvectionFoam: sweep " << sweepFluxes[s].name()
        << " max Courant " << Co << endl;
    if (culScheme && Co > 1)
    {
        WarningInFunction
            << "Courant number " << Co << " > 1 in sweep " << sweepFluxes[s].name()
            << ": CUL is unstable there; reduce deltaT" << endl;
    }
}
Info<< endl;
