/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CULtangentVof.H"
#include "addToRunTimeSelectionTable.H"
#include "zeroGradientFvPatchFields.H"
#include "emptyFvPatchFields.H"
#include "inputError.H"
#include "mathematicalConstants.H"
#include "uncorrectedSnGrad.H"
#include "fvcSurfaceIntegrate.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(CULtangentVof, 0);
    addToRunTimeSelectionTable(vofAdvection, CULtangentVof, dictionary);
}


namespace
{
    // H's patches: alpha1's coupled (processor, cyclic) and empty ones, else
    // zero-gradient, so that H at a wall or an outlet follows the cell
    Foam::wordList tangentPatchTypes(const Foam::volScalarField& alpha1)
    {
        using namespace Foam;
        wordList types(alpha1.boundaryField().size());
        forAll(types, patchi)
        {
            const fvPatchScalarField& pf = alpha1.boundaryField()[patchi];
            types[patchi] =
                pf.coupled() || isA<emptyFvPatchScalarField>(pf)
              ? pf.type()
              : zeroGradientFvPatchScalarField::typeName;
        }
        return types;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::CULtangentVof::CULtangentVof
(
    volScalarField& alpha1,
    const surfaceScalarField& phi,
    const volVectorField& U,
    const dictionary& dict
)
:
    CULvof(alpha1, phi, U, dict),
    epsilon_(dict.getOrDefault<scalar>("epsilon", 0.01)),
    volumeCorrection_(dict.getOrDefault<Switch>("volumeCorrection", true)),
    H_
    (
        IOobject
        (
            IOobject::groupName("H", alpha1.group()),
            mesh_.time().timeName(),
            mesh_
        ),
        mesh_,
        dimensionedScalar(dimless, Zero),
        tangentPatchTypes(alpha1)
    ),
    alphaOut_(alpha1.size(), -1),  // no cell is as we left it: all from alpha
    lastCorrection_(0)
{
    if (!(epsilon_ > 0 && epsilon_ < 0.5))
    {
        ekijoka::inputError
        (
            fileName(), keyPath("epsilon"),
            "must be in (0, 0.5), got " + Foam::name(epsilon_),
            "use e.g. epsilon 0.01;"
        );
    }
    Info<< "vofAdvection: CULtangent epsilon " << epsilon_
        << ", |H| <= " << gMax(mag(toH(scalarField(1, 1.0)))())
        << ", volumeCorrection " << volumeCorrection_ << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::scalarField> Foam::CULtangentVof::toH
(
    const scalarField& alpha
) const
{
    const scalar delta = 0.5*epsilon_;
    return tan
    (
        constant::mathematical::pi*(min(max(alpha, delta), 1 - delta) - 0.5)
    );
}


Foam::tmp<Foam::scalarField> Foam::CULtangentVof::toAlpha
(
    const scalarField& H
)
{
    return 0.5 + atan(H)/constant::mathematical::pi;
}


void Foam::CULtangentVof::correctVolume(const scalar target)
{
    const scalarField& V = mesh_.V().field();
    scalarField& alpha = alpha1_.primitiveFieldRef();
    const scalar tol = 1e-14*gSum(V);

    lastCorrection_ = 0;
    for (label pass = 0; pass < 20; ++pass)
    {
        const scalar dV = target - volume();
        if (mag(dV) <= tol)
        {
            break;
        }
        // The interface cells, weighted by alpha (1 - alpha); a step with
        // no partial cell left: the band of cells that differ from a face
        // neighbour, weighted by the room they have towards 1 or 0
        scalarField w(alpha*(1 - alpha));
        scalar sumWV = gSum(w*V);
        if (sumWV <= VSMALL)
        {
            const scalarField band
            (
                pos
                (
                    fvc::surfaceSum
                    (
                        mag(fv::uncorrectedSnGrad<scalar>(mesh_).snGrad(alpha1_))
                    )().primitiveField()
                  - SMALL
                )
            );
            w = dV > 0 ? band*(1 - alpha) : band*alpha;
            sumWV = gSum(w*V);
        }
        if (sumWV <= VSMALL)
        {
            WarningInFunction
                << "no interface cell: volume error " << dV
                << " not corrected" << endl;
            break;
        }
        // |k| <= 1 keeps alpha + k w within [0, 1]
        const scalar k = max(min(dV/sumWV, 1.0), -1.0);
        alpha += k*w;
        alpha1_.correctBoundaryConditions();
        lastCorrection_ += k*sumWV;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::CULtangentVof::advect()
{
    const scalar V0 = volume();
    const scalar Hmax = 1/Foam::tan(0.5*constant::mathematical::pi*epsilon_);
    scalarField& alpha = alpha1_.primitiveFieldRef();
    scalarField& H = H_.primitiveFieldRef();

    // H from alpha where alpha is not what the last step left
    {
        const scalarField Hnew(toH(alpha));
        forAll(H, celli)
        {
            if (alpha[celli] != alphaOut_[celli])
            {
                H[celli] = Hnew[celli];
            }
        }
        H_.correctBoundaryConditions();
    }

    alphaPhi_ = dimensionedScalar(alphaPhi_.dimensions(), Zero);
    for (const label s : sweeps_.order())
    {
        const surfaceScalarField phiS(sweeps_.flux(phi_, s));
        const scalarField Hs(H_.primitiveField());  // H before the sweep
        const surfaceScalarField Hf(sweep(H_, phiS, "CUL", Hs));
        alphaPhi_ += phiS*(0.5 + atan(Hf)/constant::mathematical::pi);
    }

    // Clip H to its bound; alpha from H, 0 or 1 where H is at the bound
    H = max(min(H, Hmax), -Hmax);
    H_.correctBoundaryConditions();
    alpha = toAlpha(H);
    alpha *= pos(H + Hmax*(1 - 1e-12));
    alpha = max(alpha, pos0(H - Hmax*(1 - 1e-12)));
    alpha1_.correctBoundaryConditions();

    if (volumeCorrection_)
    {
        // What entered through the (non-coupled) boundaries stays
        scalar boundaryOut = 0;
        forAll(alphaPhi_.boundaryField(), patchi)
        {
            if (!alphaPhi_.boundaryField()[patchi].coupled())
            {
                boundaryOut += sum(alphaPhi_.boundaryField()[patchi]);
            }
        }
        reduce(boundaryOut, sumOp<scalar>());

        const scalarField before(alpha);
        correctVolume(V0 - mesh_.time().deltaTValue()*boundaryOut);

        // The corrected cells carry on from their new alpha
        const scalarField Hnew(toH(alpha));
        forAll(H, celli)
        {
            if (alpha[celli] != before[celli])
            {
                H[celli] = Hnew[celli];
            }
        }
        H_.correctBoundaryConditions();
    }

    alphaOut_ = alpha;
}


// ************************************************************************* //
