//- The first pressure solve's starting value (Ekijoka).
//
//  With PIMPLE { pressureGuess extrapolate; } the first pressure corrector of
//  a time step starts from p_rgh extrapolated linearly in time,
//  p^n + (dt/dt0)(p^n - p^(n-1)), instead of p^n (pressureGuess previous,
//  the default: interFoam's). Why: where grains move smoothly the pressure
//  follows them from step to step. The first corrector stops at relTol, a
//  fixed factor below where it starts, and the final one (relTol 0) starts
//  from what the first left: a closer start saves iterations of both, and
//  the first corrector's answer, which depends on its start, moves toward
//  the exact one (test_pressure_guess: half the iterations, the particles'
//  velocities 24 times closer to those of an exactly solved pressure).
//  Where the pressure changes erratically from step to step (a start-up,
//  collisions) it can cost iterations instead. Not for packed beds: there an
//  excess pore pressure drains only over many steps, the leftovers of the
//  extrapolated start grow instead of decaying, and a bed at rest drifts
//  (docs/user-guide.md, "The first pressure guess"; off in the bed scenes).
//  p_rgh keeps two old time levels for it, and
//  p_rgh_0 is written with every time, so that a restart continues with the
//  same guess. Included in pEqn.H just before the pressure equation.

if (pimple.firstIter() && pimple.corrPISO() == 1)
{
    const word pressureGuess
    (
        pimple.dict().getOrDefault<word>("pressureGuess", "previous")
    );
    if (pressureGuess == "extrapolate")
    {
        // oldTime() stores p^n on the step's first call, and its own
        // oldTime() is p^(n-1); a restart reads them back from p_rgh_0
        const volScalarField& p0 = p_rgh.oldTime();
        const volScalarField& p00 = p0.oldTime();

        // not on a run's first two steps: the second's last change is the
        // start's own jump from the initial fields (the run's step index,
        // which a restart keeps)
        if (runTime.timeIndex() > 2)
        {
            const scalar stretch =
                runTime.deltaTValue()/runTime.deltaT0Value();

            p_rgh.primitiveFieldRef() =
                p0.primitiveField()
              + stretch*(p0.primitiveField() - p00.primitiveField());
            p_rgh.correctBoundaryConditions();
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
}
