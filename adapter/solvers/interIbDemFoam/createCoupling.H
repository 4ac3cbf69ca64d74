//- Ekijoka: the DEM coupling (inactive without constant/demProperties) and the
//  immersed boundary (inactive without its sub-dictionary there)
ekijoka::demCoupling coupling(mesh, g.value());
coupling.checkDeltaT(runTime);

ekijoka::immersedBoundary ib
(
    mesh, coupling.cloud(), coupling.ibDict(), coupling.dictFile()
);
coupling.attach(ib);
ib.update(rho, U);
coupling.write(runTime);
