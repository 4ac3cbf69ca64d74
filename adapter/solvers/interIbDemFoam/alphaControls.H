//- Differs from upstream (src/finiteVolume/cfdTools/general/include/
//  alphaControls.H, v1912): with a vofAdvection `method` the method reads
//  its own keys, so only nAlphaSubCycles is needed (default 1). Without one
//  this is upstream's text and required keys.
const dictionary& alphaControls = mesh.solverDict(alpha1.name());

label nAlphaCorr
(
    vofAdvector.valid()
  ? alphaControls.getOrDefault<label>("nAlphaCorr", 1)
  : alphaControls.get<label>("nAlphaCorr")
);

label nAlphaSubCycles
(
    vofAdvector.valid()
  ? alphaControls.getOrDefault<label>("nAlphaSubCycles", 1)
  : alphaControls.get<label>("nAlphaSubCycles")
);

bool MULESCorr(alphaControls.lookupOrDefault("MULESCorr", false));

// Apply the compression correction from the previous iteration
// Improves efficiency for steady-simulations but can only be applied
// once the alpha field is reasonably steady, i.e. fully developed
bool alphaApplyPrevCorr
(
    alphaControls.lookupOrDefault("alphaApplyPrevCorr", false)
);

// Isotropic compression coefficient
scalar icAlpha
(
    alphaControls.lookupOrDefault<scalar>("icAlpha", 0)
);

// Shear compression coefficient
scalar scAlpha
(
    alphaControls.lookupOrDefault<scalar>("scAlpha", 0)
);
