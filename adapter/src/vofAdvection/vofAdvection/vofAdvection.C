/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "vofAdvection.H"
#include "dictionaryChecks.H"
#include "surfaceInterpolate.H"
#include "fvMesh.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(vofAdvection, 0);
    defineRunTimeSelectionTable(vofAdvection, dictionary);
}


const Foam::wordList& Foam::vofAdvection::commonKeys()
{
    // The alpha solver dictionary is shared: the solver's sub-cycling, the
    // linear solver of MULESCorr, MULES's limiter, and every method's own
    // keys, so switching method never makes a case invalid. A key in none
    // of these is a typo.
    static const wordList keys
    ({
        "method", "nAlphaSubCycles", "nAlphaCorr",
        // linear solver (MULESCorr's implicit predictor)
        "solver", "smoother", "preconditioner", "tolerance", "relTol",
        "nSweeps", "minIter", "maxIter",
        // MULES and interFoam
        "MULESCorr", "cAlpha", "nLimiterIter", "extremaCoeff",
        "boundaryExtremaCoeff", "alphaApplyPrevCorr", "icAlpha", "scAlpha",
        // isoAdvection (v1912)
        "nAlphaBounds", "isoFaceTol", "surfCellTol", "gradAlphaNormal",
        "writeIsoFaces", "snapTol", "clip", "writeSurfCells",
        "writeBoundedCells",
        // CULtangent
        "epsilon", "beta"
    });
    return keys;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::vofAdvection::vofAdvection
(
    volScalarField& alpha1,
    const surfaceScalarField& phi,
    const volVectorField& U,
    const dictionary& dict
)
:
    mesh_(alpha1.mesh()),
    alpha1_(alpha1),
    phi_(phi),
    U_(U),
    dict_(dict),
    alphaPhi_
    (
        IOobject
        (
            IOobject::groupName("alphaPhi", alpha1.group()),
            mesh_.time().timeName(),
            mesh_
        ),
        phi*fvc::interpolate(alpha1)
    )
{
    // Track the old-time level from the start (sub-cycling, outer loops)
    alpha1_.oldTime();
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::string Foam::vofAdvection::keyPath(const word& key) const
{
    return "solvers." + alpha1_.name() + "." + key;
}


void Foam::vofAdvection::checkKeys() const
{
    const wordList& valid = commonKeys();
    for (const entry& e : dict_)
    {
        if (!valid.found(e.keyword()))
        {
            OStringStream list;
            for (const word& w : valid) list << ' ' << w;
            ekijoka::inputError
            (
                fileName(), keyPath(e.keyword()), "unknown key",
                "check the spelling; valid keys are:" + list.str()
            );
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::surfaceScalarField> Foam::vofAdvection::rhoPhi
(
    const dimensionedScalar& rho1,
    const dimensionedScalar& rho2
) const
{
    return tmp<surfaceScalarField>::New
    (
        "rhoPhi",
        alphaPhi_*(rho1 - rho2) + phi_*rho2
    );
}


Foam::scalar Foam::vofAdvection::volume() const
{
    return gSum(alpha1_.primitiveField()*mesh_.V().field());
}


// ************************************************************************* //
