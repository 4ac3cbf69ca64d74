//- Ekijoka: the DEM coupling (inactive with particles none) and the
//  immersed boundary (inactive with coupling none), as the scene declares
ekijoka::demCoupling coupling(mesh, scene);
coupling.checkDeltaT(runTime);

ekijoka::immersedBoundary ib
(
    mesh, coupling.cloud(), coupling.ibDict(), coupling.dictFile()
);
coupling.attach(ib);
ib.update(rho, U, coupling.gravity());   // g - a(t) when shaken
coupling.write(runTime);
