/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::MULESvof

Description
    vofAdvection method MULES: the algebraic VoF of interFoam's alphaEqn.H
    (v1912, Euler in time): the flux phi alpha_f plus the compression flux
    phir alpha (1 - alpha) with phir = cAlpha |phi|/|Sf| nHatf, limited by
    MULES so alpha stays in [0, 1] and the volume is kept. With MULESCorr
    an implicit upwind predictor is solved first and MULES limits only the
    higher-order correction (then the alpha Courant number may exceed 1).

    The face schemes are interFoam's fvSchemes entries div(phi,alpha) and
    div(phirb,alpha); the interface normal is interfaceProperties' own:
    nHatf = (grad_f alpha/(|grad_f alpha| + deltaN)) & Sf with
    grad(alpha) from gradSchemes "nHat" (the default), but without the
    contact-angle correction at walls: a case with a contact-angle boundary
    condition should leave `method` out (stock interFoam alpha equation).

    Not supported (use the stock path, no `method`): CrankNicolson ddt,
    alphaApplyPrevCorr, icAlpha, scAlpha, local time stepping.

Usage
    \verbatim
    "alpha.water.*"
    {
        method       MULES;
        nAlphaCorr   2;
        cAlpha       1;
        MULESCorr    no;
        nLimiterIter 3;      // MULES's own
        // with MULESCorr yes: solver smoothSolver; smoother symGaussSeidel;
        // tolerance 1e-8; relTol 0;
    }
    \endverbatim

    \table
        Property   | Description                         | Type   | Required | Default
        nAlphaCorr | MULES passes per (sub-)step         | label  | no       | 1
        cAlpha     | compression coefficient             | scalar | no       | 1
        MULESCorr  | implicit upwind predictor           | Switch | no       | no
    \endtable

SourceFiles
    MULESvof.C

\*---------------------------------------------------------------------------*/

#ifndef MULESvof_H
#define MULESvof_H

#include "vofAdvection.H"
#include "Switch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class MULESvof
:
    public vofAdvection
{
    // Private Data

        label nAlphaCorr_;
        scalar cAlpha_;
        Switch MULESCorr_;

        //- interfaceProperties' stabilisation of the normal
        dimensionedScalar deltaN_;


    // Private Member Functions

        //- The interface normal flux nHat_f & Sf from the current alpha1
        tmp<surfaceScalarField> nHatf() const;


public:

    TypeName("MULES");

    MULESvof
    (
        volScalarField& alpha1,
        const surfaceScalarField& phi,
        const volVectorField& U,
        const dictionary& dict
    );

    virtual ~MULESvof() = default;

    virtual void advect();

    virtual bool conservative() const
    {
        return true;
    }
};


} // End namespace Foam

#endif

// ************************************************************************* //
