/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CULvof.H"
#include "addToRunTimeSelectionTable.H"
#include "surfaceInterpolationScheme.H"
#include "fvcSurfaceIntegrate.H"
#include "ITstream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(CULvof, 0);
    addToRunTimeSelectionTable(vofAdvection, CULvof, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::CULvof::CULvof
(
    volScalarField& alpha1,
    const surfaceScalarField& phi,
    const volVectorField& U,
    const dictionary& dict
)
:
    vofAdvection(alpha1, phi, U, dict),
    sweeps_(alpha1.mesh(), keyPath("method"))
{
    checkKeys();
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::tmp<Foam::surfaceScalarField> Foam::CULvof::sweep
(
    volScalarField& f,
    const surfaceScalarField& phiS,
    const word& scheme,
    const scalarField& dilatationFactor
) const
{
    // The scheme is fixed by the method, not read from fvSchemes; a token
    // stream, as fvSchemes gives, ends after the name (no gradient entry)
    ITstream schemeData(scheme, tokenList(1, token(scheme)));
    tmp<surfaceScalarField> tff
    (
        surfaceInterpolationScheme<scalar>::New(mesh_, phiS, schemeData)
       ->interpolate(f)
    );

    const scalar deltaT = mesh_.time().deltaTValue();
    f.primitiveFieldRef() -=
        deltaT
       *(
            fvc::surfaceIntegrate(phiS*tff())().primitiveField()
          - dilatationFactor*fvc::surfaceIntegrate(phiS)().primitiveField()
        );
    f.correctBoundaryConditions();

    return tff;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::CULvof::advect()
{
    // Weymouth & Yue's indicator at the start of the step, for all sweeps
    const scalarField indicator(pos0(alpha1_.primitiveField() - 0.5));

    alphaPhi_ = dimensionedScalar(alphaPhi_.dimensions(), Zero);
    for (const label s : sweeps_.order())
    {
        const surfaceScalarField phiS(sweeps_.flux(phi_, s));
        alphaPhi_ += phiS*sweep(alpha1_, phiS, "CULbounded", indicator);
    }
}


// ************************************************************************* //
