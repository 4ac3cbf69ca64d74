//- Ekijoka: the DEM coupling (inactive with particles none) and the
//  immersed boundary (inactive with coupling none), as the scene declares
ekijoka::demCoupling coupling(mesh, scene);
coupling.checkDeltaT(runTime);

ekijoka::immersedBoundary ib
(
    mesh, coupling.cloud(), coupling.ibDict(), coupling.dictFile()
);
coupling.attach(ib);
if (ib.solidMixture())
{
    ekijoka::inputError
    (
        coupling.dictFile(), "immersedBoundary.solidMixture",
        "needs a fluid whose density the pressure step takes from a field "
        "(interIbDemFoam); pimpleIbDemFoam's single phase has one density",
        "remove solidMixture, or run fluid waterAir (interIbDemFoam)"
    );
}
if (ib.active())
{
    ib.update(rhoIb(), U, scene.g());
}
coupling.write(runTime);
