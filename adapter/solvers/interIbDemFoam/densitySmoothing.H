//- The density function seen by the pressure and viscous terms (Ekijoka).
//
//  With PIMPLE { densitySmoothing N; } (N >= 1 passes; default 0 = off) the
//  volume fraction is smoothed by N passes of a face-average filter before it
//  makes the density and viscosity of those terms, as the seed does for large
//  density ratios; transport (ddt(rho,U), div(rhoPhi,U)) keeps the sharp rho,
//  so mass and momentum stay consistent with the alpha fluxes. One pass on a
//  uniform Cartesian mesh is the 1-2-1 filter in each direction (variance
//  1/2 cell^2 per direction and pass): N passes widen a sharp interface's
//  10-90 % thickness to about 1.8 sqrt(N) cells.
//
//  Defines: densitySmoothing (passes), rhoP (the pressure density) and
//  rhoRatio = rho/rhoP (1 when off), which scales 1/A in pEqn.H so that the
//  pressure, gravity and surface-tension accelerations are divided by rhoP.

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

volScalarField rhoP("rhoP", alphaP*rho1 + (scalar(1) - alphaP)*rho2);
if (densitySmoothing == 0)
{
    rhoP = rho;   // bit for bit interFoam's rho when off
}
const volScalarField rhoRatio("rhoRatio", rho/rhoP);
