//- Ekijoka: what the immersed boundary needs of a kinematic single-phase
//  flow, only with coupling immersedBoundary: the fluid density rho (from
//  transportProperties, uniform) as a field. Nothing is allocated otherwise.
autoPtr<volScalarField> rhoIbPtr;
if (scene.immersedBoundary())
{
    const scalar rhoFluid = ekijoka::readRequired<scalar>
    (
        laminarTransport, "rho", "constant/transportProperties", "rho 1000;"
    );
    if (rhoFluid <= 0)
    {
        ekijoka::inputError
        (
            "constant/transportProperties", "rho",
            "must be positive, not " + Foam::name(rhoFluid),
            "give the fluid's density in kg/m^3 (water: rho 1000;)"
        );
    }
    rhoIbPtr.reset
    (
        new volScalarField
        (
            IOobject("rho", runTime.timeName(), mesh),
            mesh,
            dimensionedScalar("rho", dimDensity, rhoFluid)
        )
    );
}
auto rhoIb = [&]() -> const volScalarField& { return rhoIbPtr(); };

// the last corrector's splitting momentum, given back next step when
// PIMPLE { splittingLag return; } (splittingLag.H)
ekijoka::splittingLag splitLag
(
    mesh, pimple.dict(), scene.immersedBoundary(), dimVelocity/dimTime   // H's dimensions
);
