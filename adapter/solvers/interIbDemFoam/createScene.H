//- Ekijoka: the scene's declared effects (constant/sceneProperties, see
//  sceneProperties.H), checked before any field is read so that a scene
//  this solver cannot do, or one whose files contradict it, is refused in
//  one line
ekijoka::sceneProperties scene(runTime, "interIbDemFoam");
scene.checkFluid(mesh);
scene.print(Info);
