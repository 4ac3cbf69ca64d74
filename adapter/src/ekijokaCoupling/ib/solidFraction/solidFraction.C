#include "solidFraction.H"
#include "dictionaryChecks.H"


Foam::ekijoka::solidFraction::solidFraction
(
    const particleStencils& stencils,
    const dictionary* dict,
    const fileName& dictFile
)
:
    stencils_(stencils),
    width_(1),
    mixture_(false),
    viscosity_(-1),
    phiS_
    (
        IOobject
        (
            "phiS", stencils.mesh().time().timeName(), stencils.mesh(),
            IOobject::NO_READ,
            dict ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
        ),
        stencils.mesh(), dimensionedScalar(dimless, Zero)
    )
{
    if (!dict) return;

    const dictionary& d = *dict;
    mixture_ = readOptional<Switch>(d, "solidMixture", Switch(false), dictFile);
    width_ = readOptional<scalar>(d, "solidWidth", 1.0, dictFile);
    viscosity_ = readOptional<scalar>(d, "solidViscosity", -1.0, dictFile);
    if (d.found("solidViscosity") && (!mixture_ || viscosity_ < 0))
    {
        inputError
        (
            dictFile, "immersedBoundary.solidViscosity",
            mixture_ ? "must not be negative" : "is used only with solidMixture on",
            mixture_ ? "give mu_s in Pa s, e.g. solidViscosity 1e-3;"
                     : "add solidMixture on; or remove solidViscosity"
        );
    }
}


Foam::scalar Foam::ekijoka::solidFraction::rampCentre(const scalar R) const
{
    // A ramp of half-width w centred on radius rho holds the volume of a
    // sphere of radius rho^3 + rho w^2 (a disk: rho^2 + w^2/3): centre it where
    // that equals the particle's volume, so that sum(phiS V) = V_p and the
    // buoyancy in the momentum-exchange load is right at any resolution.
    const scalar w = width_*stencils_.cellSize();
    if (stencils_.emptyDir() >= 0)
    {
        return Foam::sqrt(max(sqr(R) - sqr(w)/3, sqr(0.1*R)));
    }
    scalar rho = R;
    for (int i = 0; i < 30; ++i)
    {
        const scalar step =
            (pow3(rho) + rho*sqr(w) - pow3(R))/(3*sqr(rho) + sqr(w));
        rho -= step;
        if (mag(step) < 1e-14*R) break;
    }
    return rho;
}


Foam::scalar Foam::ekijoka::solidFraction::ramp
(
    const scalar d,
    const scalar R,
    const scalar centre
) const
{
    const scalar shifted = d + R - centre;
    return min(max(0.5*(1 - shifted/(width_*stencils_.cellSize())), 0.0), 1.0);
}


void Foam::ekijoka::solidFraction::update()
{
    for (const label c : stencils_.previousCells())
    {
        phiS_[c] = 0;
    }
    const particleCloud& cloud = stencils_.cloud();
    scalarField centre(cloud.size());
    forAll(centre, p)
    {
        centre[p] = rampCentre(stencils_.fluidRadius(p));
    }
    for (const label c : stencils_.cells())
    {
        const label k = stencils_.nearest(c);
        phiS_[c] = ramp(stencils_.distance(c), stencils_.fluidRadius(k), centre[k]);
    }
    phiS_.correctBoundaryConditions();
}


void Foam::ekijoka::solidFraction::mixDensity
(
    const volScalarField& rho,
    volScalarField& rhoP
)
{
    if (!mixture_) return;
    const DynamicList<label>& cells = stencils_.cells();
    const particleCloud& cloud = stencils_.cloud();
    mixRatio_.setSize(cells.size());
    forAll(cells, i)
    {
        const label c = cells[i];
        rhoP[c] += phiS_[c]*(cloud.density[stencils_.nearest(c)] - rhoP[c]);
        mixRatio_[i] = rhoP[c]/rho[c];
    }
    rhoP.correctBoundaryConditions();
}


void Foam::ekijoka::solidFraction::mixViscosity(volScalarField& mu) const
{
    if (!mixture_ || viscosity_ < 0) return;
    for (const label c : stencils_.cells())
    {
        mu[c] += phiS_[c]*(viscosity_ - mu[c]);
    }
    mu.correctBoundaryConditions();
}
