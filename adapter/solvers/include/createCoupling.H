//- Ekijoka: the DEM coupling (inactive with particles none) and the
//  immersed boundary (inactive with coupling none), as the scene declares;
//  shared by interIbDemFoam and pimpleIbDemFoam. The solver gives rhoIb(),
//  the density the IB weighs the fluid with (its createIbFields.H).
//  attach refuses an IB option the scene's fluid cannot do (solidMixture
//  needs waterAir).
ekijoka::demCoupling coupling(mesh, scene);
coupling.checkDeltaT(runTime);

ekijoka::immersedBoundary ib
(
    mesh, coupling.cloud(), coupling.ibDict(), coupling.dictFile()
);
coupling.attach(ib);
if (ib.active())
{
    ib.update(rhoIb(), U, coupling.gravity());   // g - a(t) when shaken
}
coupling.write(runTime);
