//- Ekijoka: the scene's declared effects (constant/sceneProperties, see
//  sceneProperties.H), checked before any field is read
ekijoka::sceneProperties scene(runTime, "pimpleIbDemFoam");
scene.checkFluid(mesh);
scene.print(Info);
