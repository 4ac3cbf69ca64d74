/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "MULESvof.H"
#include "addToRunTimeSelectionTable.H"
#include "CMULES.H"
#include "EulerDdtScheme.H"
#include "gaussConvectionScheme.H"
#include "upwind.H"
#include "fvcFlux.H"
#include "fvcGrad.H"
#include "surfaceInterpolate.H"
#include "fvMatrices.H"
#include "inputError.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(MULESvof, 0);
    addToRunTimeSelectionTable(vofAdvection, MULESvof, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::MULESvof::MULESvof
(
    volScalarField& alpha1,
    const surfaceScalarField& phi,
    const volVectorField& U,
    const dictionary& dict
)
:
    vofAdvection(alpha1, phi, U, dict),
    nAlphaCorr_(dict.getOrDefault<label>("nAlphaCorr", 1)),
    cAlpha_(dict.getOrDefault<scalar>("cAlpha", 1)),
    MULESCorr_(dict.getOrDefault<Switch>("MULESCorr", false)),
    deltaN_("deltaN", 1e-8/cbrt(average(alpha1.mesh().V())))
{
    checkKeys();
    // The predictor's flux (MULESCorr), as interFoam's createFields.H asks
    mesh_.setFluxRequired(alpha1_.name());
    for (const word key : {"icAlpha", "scAlpha"})
    {
        if (dict.getOrDefault<scalar>(key, 0) != 0)
        {
            ekijoka::inputError
            (
                fileName(), keyPath(key), "not supported by method MULES",
                "remove it, or remove method to use interFoam's own alphaEqn"
            );
        }
    }
    if (dict.getOrDefault<Switch>("alphaApplyPrevCorr", false))
    {
        ekijoka::inputError
        (
            fileName(), keyPath("alphaApplyPrevCorr"),
            "not supported by method MULES",
            "remove it, or remove method to use interFoam's own alphaEqn"
        );
    }
    Info<< "vofAdvection: MULES nAlphaCorr " << nAlphaCorr_ << ", cAlpha "
        << cAlpha_ << ", MULESCorr " << MULESCorr_ << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::surfaceScalarField> Foam::MULESvof::nHatf() const
{
    // As interfaceProperties::calculateK, without the contact angle
    const volVectorField gradAlpha(fvc::grad(alpha1_, "nHat"));
    const surfaceVectorField gradAlphaf(fvc::interpolate(gradAlpha));
    return (gradAlphaf/(mag(gradAlphaf) + deltaN_)) & mesh_.Sf();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::MULESvof::advect()
{
    // interFoam's alphaEqn.H with Euler, no sources (alphaSuSp.H: zeroField)
    const word alphaScheme("div(phi,alpha)");
    const word alpharScheme("div(phirb,alpha)");

    surfaceScalarField phic(cAlpha_*mag(phi_/mesh_.magSf()));
    // Do not compress at non-coupled boundary faces (inlets, outlets)
    for (fvsPatchScalarField& phicp : phic.boundaryFieldRef())
    {
        if (!phicp.coupled())
        {
            phicp == 0;
        }
    }

    volScalarField alpha2(1.0 - alpha1_);

    if (MULESCorr_)
    {
        fvScalarMatrix alpha1Eqn
        (
            fv::EulerDdtScheme<scalar>(mesh_).fvmDdt(alpha1_)
          + fv::gaussConvectionScheme<scalar>
            (
                mesh_,
                phi_,
                upwind<scalar>(mesh_, phi_)
            ).fvmDiv(phi_, alpha1_)
        );
        alpha1Eqn.solve();
        alphaPhi_ = alpha1Eqn.flux();
        alpha2 = 1.0 - alpha1_;
    }

    for (label aCorr = 0; aCorr < nAlphaCorr_; ++aCorr)
    {
        const surfaceScalarField phir(phic*nHatf());

        tmp<surfaceScalarField> talphaPhi1Un
        (
            fvc::flux(phi_, alpha1_, alphaScheme)
          + fvc::flux(-fvc::flux(-phir, alpha2, alpharScheme), alpha1_, alpharScheme)
        );

        if (MULESCorr_)
        {
            tmp<surfaceScalarField> talphaPhi1Corr(talphaPhi1Un() - alphaPhi_);
            const volScalarField alpha10("alpha10", alpha1_);

            MULES::correct
            (
                geometricOneField(),
                alpha1_,
                talphaPhi1Un(),
                talphaPhi1Corr.ref(),
                zeroField(),
                zeroField(),
                oneField(),
                zeroField()
            );

            // Under-relax the correction for all but the 1st corrector
            if (aCorr == 0)
            {
                alphaPhi_ += talphaPhi1Corr();
            }
            else
            {
                alpha1_ = 0.5*alpha1_ + 0.5*alpha10;
                alphaPhi_ += 0.5*talphaPhi1Corr();
            }
        }
        else
        {
            alphaPhi_ = talphaPhi1Un;

            MULES::explicitSolve
            (
                geometricOneField(),
                alpha1_,
                phi_,
                alphaPhi_,
                zeroField(),
                zeroField(),
                oneField(),
                zeroField()
            );
        }

        alpha2 = 1.0 - alpha1_;
    }
}


// ************************************************************************* //
