//- The density function seen by the pressure and viscous terms (Ekijoka).
//
//  With PIMPLE { densitySmoothing N; } (N >= 1 passes; default 0 = off) the
//  volume fraction is smoothed by N passes of a face-average filter before it
//  makes the density and viscosity of those terms, as the seed does for large
//  density ratios; transport (ddt(rho,U), div(rhoPhi,U)) keeps the sharp rho,
//  so mass and momentum stay consistent with the alpha fluxes. One pass on a
//  uniform Cartesian mesh in D dimensions is alpha/2 plus 1/(4D) of each
//  neighbour: across a plane interface a filter of variance 1/(2D) cell^2,
//  so N passes spread a sharp step over a 10-90 % thickness of
//  2.56 sqrt(N/(2D)) cells (1.3 sqrt(N) in 2D, 1.0 sqrt(N) in 3D).
//
//  With immersedBoundary { solidMixture on; } the particles' solid density
//  function enters rhoP too (the seed's three-phase field; the IB remembers
//  rhoP/rho for the load), and their viscosity the viscous term's mu (UEqn.H).
//  The solid's weight stays LIGGGHTS's (m g): the gravity terms take rhoG,
//  rhoP without the solid. (With the solid's weight on the grid the forcing
//  must hold a heavy body inside the fluid, and what the cell-centred forcing
//  does not hold at the faces leaks as a flux through the particle: 19 mm/s
//  of spurious current at a resting sphere of density 2500, d/h 4.)
//
//  Defines: densitySmoothing (passes), sharpDensity (neither on), rhoP (the
//  pressure density), rhoG (the gravity density) and rhoRatio = rho/rhoP
//  (left empty when sharpDensity: it would be 1), which scales 1/A in
//  pEqn.H so that the pressure, gravity and surface-tension accelerations
//  are divided by rhoP.

const label densitySmoothing =
    pimple.dict().getOrDefault<label>("densitySmoothing", 0);

if (densitySmoothing < 0)
{
    ekijoka::inputError
    (
        "system/fvSolution", "PIMPLE.densitySmoothing",
        "negative number of passes " + Foam::name(densitySmoothing),
        "give the number of smoothing passes (0 = off, 1 or 2 typical)"
    );
}

tmp<volScalarField> tAlphaP(alpha1);
for (label pass = 0; pass < densitySmoothing; ++pass)
{
    tAlphaP = fvc::average(fvc::interpolate(tAlphaP()));
}
const volScalarField& alphaP = tAlphaP();

// Sharp density (no smoothing, no solid in rho): rhoP is interFoam's rho
// itself and rhoRatio 1, so neither is built nor multiplied by (bit for bit
// interFoam; a few whole-mesh operations fewer per corrector)
const bool sharpDensity = densitySmoothing == 0 && !ib.solidMixture();
tmp<volScalarField> tRhoP(rho);
if (densitySmoothing > 0)
{
    tRhoP = volScalarField::New("rhoP", alphaP*rho1 + (scalar(1) - alphaP)*rho2);
}
else if (!sharpDensity)
{
    tRhoP = volScalarField::New("rhoP", rho);
}
// rhoG is rhoP itself unless the solid mixes in (no copy per iteration then)
tmp<volScalarField> tRhoG(tRhoP());
if (ib.solidMixture())
{
    tRhoG = volScalarField::New("rhoG", tRhoP());
    ib.mixSolidDensity(rho, tRhoP.ref());
}
const volScalarField& rhoP = tRhoP();
const volScalarField& rhoG = tRhoG();
tmp<volScalarField> rhoRatio;
if (!sharpDensity)
{
    rhoRatio = volScalarField::New("rhoRatio", rho/rhoP);
}
