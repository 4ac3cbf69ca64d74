//- pimpleFoam's pEqn.H (v1912) with direct forcing: the IB force density
//  enters HbyA, so that the pressure equation sees it, and after the
//  velocity correction the forcing is corrected toward the no-slip target.
//  The equations are kinematic and the forcing a force density: the IB
//  gets rAU/rho (ibRAU), so that rAU f is the same velocity either way.
volScalarField rAU(1.0/UEqn.A());
volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
tmp<volScalarField> ibRAU;
if (ib.active())
{
    ekijoka::stepTimes::scope tIb(coupling.times(), ekijoka::stepTimes::ib);
    ibRAU = rAU/rhoIb();
    splitLag.addTo
    (
        HbyA, rAU, UEqn,
        pimple.firstIter() && pimple.corrPISO() == 1,
        pimple.finalIter() && pimple.corrPISO() == pimple.nCorrPISO()
    );
    ib.addForcing(HbyA, ibRAU());
}
surfaceScalarField phiHbyA
(
    "phiHbyA",
    fvc::flux(HbyA)
  + MRF.zeroFilter(fvc::interpolate(rAU)*fvc::ddtCorr(U, phi, Uf))
);

MRF.makeRelative(phiHbyA);

if (p.needReference())
{
    fvc::makeRelative(phiHbyA, U);
    adjustPhi(phiHbyA, U, p);
    fvc::makeAbsolute(phiHbyA, U);
}

tmp<volScalarField> rAtU(rAU);

if (pimple.consistent())
{
    rAtU = 1.0/max(1.0/rAU - UEqn.H1(), 0.1/rAU);
    phiHbyA +=
        fvc::interpolate(rAtU() - rAU)*fvc::snGrad(p)*mesh.magSf();
    HbyA -= (rAU - rAtU())*fvc::grad(p);
}

if (pimple.nCorrPISO() <= 1 && !splitLag.on())
{
    tUEqn.clear();
}

// Update the pressure BCs to ensure flux consistency
constrainPressure(p, U, phiHbyA, rAtU(), MRF);

// The last corrector of the step, asked inside the loop below: after it
// finalInnerIter() is false (correctNonOrthogonal resets its counter), and
// the IB would never take the step's slip
bool finalCorrector = false;

// Non-orthogonal pressure corrector loop
while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(rAtU(), p) == fvc::div(phiHbyA)
    );

    pEqn.setReference(pRefCell, pRefValue);

    pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux();
        finalCorrector = pimple.finalInnerIter();
    }
}

#include "continuityErrs.H"

// Explicitly relax pressure for momentum corrector
p.relax();

U = HbyA - rAtU*fvc::grad(p);
U.correctBoundaryConditions();
fvOptions.correct(U);
if (ib.active())
{
    ekijoka::stepTimes::scope tIb(coupling.times(), ekijoka::stepTimes::ib);
    ib.correct(U, ibRAU(), finalCorrector);
    splitLag.update(UEqn);
}

// Correct Uf if the mesh is moving
fvc::correctUf(Uf, U, phi);

// Make the fluxes relative to the mesh motion
fvc::makeRelative(phi, U);
