//- Ekijoka: one time step of the coupled run, after ++runTime; the same in
//  interIbDemFoam and pimpleIbDemFoam. What differs between the two comes
//  from the solver's own folder (first on its include path): pimpleLoop.H
//  (the fluid, with the direct forcing in its pEqn.H), ibLoads.H (the
//  particles' loads from its fields) and rhoIb() (createIbFields.H).
//
//  couple (on a coupling step: send the loads, run the DEM, receive the
//  particles) -> the particles' cells and forcing targets (IB) -> PIMPLE
//  loop -> the particles' loads (IB) -> guards -> write. Each part's time
//  goes to its stepTimes entry (the per-step split in the log).
coupling.evolve(runTime);

if (ib.active())
{
    ekijoka::stepTimes::scope t(coupling.times(), ekijoka::stepTimes::ib);
    ib.update(rhoIb(), U, coupling.gravity());   // g - a(t) when shaken
}

{
    ekijoka::stepTimes::scope t(coupling.times(), ekijoka::stepTimes::fluid);
    #include "pimpleLoop.H"
}

if (ib.active())
{
    ekijoka::stepTimes::scope t(coupling.times(), ekijoka::stepTimes::ib);
    #include "ibLoads.H"
}

{
    ekijoka::stepTimes::scope t(coupling.times(), ekijoka::stepTimes::guards);
    coupling.checkStep();   // a broken step stops here, unwritten
}
{
    ekijoka::stepTimes::scope t(coupling.times(), ekijoka::stepTimes::output);
    runTime.write();
    coupling.write(runTime);
}

runTime.printExecutionTime(Info);
coupling.endStep();
