//- Ekijoka: the DEM coupling (inactive without constant/demProperties)
ekijoka::demCoupling coupling(mesh, g.value());
coupling.checkDeltaT(runTime);
coupling.write(runTime);
