//- One explicit step of T over all sweeps (order alternating each step);
//  each sweep is L_s(T) = -div(phi_s, T) + T^n div(phi_s), by Euler or SSP-RK3

const scalarField Tn(T.primitiveField());
const scalar deltaT = runTime.deltaTValue();
const label nSweeps = sweepFluxes.size();
const bool forward = runTime.timeIndex() % 2 == 1;

for (label k = 0; k < nSweeps; ++k)
{
    const surfaceScalarField& phiS = sweepFluxes[forward ? k : nSweeps - 1 - k];
    const scalarField dilatation(Tn*fvc::div(phiS)().primitiveField());

    // T + deltaT L_s(T) for the current T, boundary values refreshed after
    auto eulerStage = [&]() -> tmp<scalarField>
    {
        return T.primitiveField()
          - deltaT*(fvc::div(phiS, T, "div(phi,T)")().primitiveField() - dilatation);
    };

    if (timeIntegration == "Euler")
    {
        T.primitiveFieldRef() = eulerStage();
        T.correctBoundaryConditions();
    }
    else  // Shu-Osher SSP-RK3
    {
        const scalarField T0(T.primitiveField());
        T.primitiveFieldRef() = eulerStage();
        T.correctBoundaryConditions();
        T.primitiveFieldRef() = 0.75*T0 + 0.25*eulerStage();
        T.correctBoundaryConditions();
        T.primitiveFieldRef() = T0/3 + 2.0/3*eulerStage();
        T.correctBoundaryConditions();
    }
}

Info<< "Time = " << runTime.timeName() << "  T min " << gMin(T.primitiveField())
    << " max " << gMax(T.primitiveField()) << endl;
