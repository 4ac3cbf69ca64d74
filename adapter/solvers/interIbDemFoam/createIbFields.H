//- Ekijoka: what the immersed boundary takes of the two-phase flow (the
//  shared createCoupling.H and coupledTimeStep.H ask for rhoIb()): the
//  mixture density rho of createFields.H, the one the momentum equation
//  holds. Nothing is allocated.
auto rhoIb = [&]() -> const volScalarField& { return rho; };

// the last corrector's splitting momentum, given back next step when
// PIMPLE { splittingLag return; } (splittingLag.H)
ekijoka::splittingLag splitLag
(
    mesh, pimple.dict(), scene.immersedBoundary(), dimDensity*dimVelocity/dimTime   // H's dimensions
);
