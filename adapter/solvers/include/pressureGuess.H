//- The first pressure solve's starting value (Ekijoka).
//
//  With PIMPLE { pressureGuess extrapolate; } the first pressure corrector of
//  a time step starts from the pressure extrapolated linearly in time,
//  p^n + (dt/dt0)(p^n - p^(n-1)), instead of p^n (pressureGuess previous,
//  the default: interFoam's and pimpleFoam's). Why: where grains move
//  smoothly the pressure follows them from step to step. The first corrector
//  stops at relTol, a fixed factor below where it starts, and the final one
//  (relTol 0) starts from what the first left: a closer start saves
//  iterations of both, and the first corrector's answer, which depends on
//  its start, moves toward the exact one (test_pressure_guess: half the
//  iterations, the particles' velocities 24 times closer to those of an
//  exactly solved pressure). Where the pressure changes erratically from
//  step to step (a start-up, collisions) it can cost iterations instead.
//  Not for packed beds: there an excess pore pressure drains only over many
//  steps, the leftovers of the extrapolated start grow instead of decaying,
//  and a bed at rest drifts (docs/user-guide.md, "The first pressure guess";
//  off in the bed scenes). The pressure keeps two old time levels for it,
//  and its _0 field is written with every time, so that a restart continues
//  with the same guess.
//
//  Included once per time step, with pGuessed a reference to the pressure
//  solved for: interIbDemFoam's pEqn.H, in the first corrector just before
//  the pressure equation (p_rgh; no momentum predictor, so nothing before
//  used it); pimpleIbDemFoam's PIMPLE loop before UEqn.H (the kinematic p),
//  so that its momentum predictor takes the extrapolated gradient too and
//  the first corrector starts from a pressure that fits the predicted
//  velocity.

const word pressureGuess
(
    pimple.dict().getOrDefault<word>("pressureGuess", "previous")
);
if (pressureGuess == "extrapolate")
{
    // oldTime() stores p^n on the step's first call, and its own
    // oldTime() is p^(n-1); a restart reads them back from the _0 field
    const volScalarField& p0 = pGuessed.oldTime();
    const volScalarField& p00 = p0.oldTime();

    // not on a run's first two steps: the second's last change is the
    // start's own jump from the initial fields (the run's step index,
    // which a restart keeps)
    if (runTime.timeIndex() > 2)
    {
        const scalar stretch =
            runTime.deltaTValue()/runTime.deltaT0Value();

        pGuessed.primitiveFieldRef() =
            p0.primitiveField()
          + stretch*(p0.primitiveField() - p00.primitiveField());
        pGuessed.correctBoundaryConditions();
    }
}
else if (pressureGuess != "previous")
{
    ekijoka::inputError
    (
        "system/fvSolution", "PIMPLE.pressureGuess",
        "unknown value '" + pressureGuess + "'",
        "use previous (interFoam's: start from the last pressure) or"
        " extrapolate (linear in time)"
    );
}
