/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::CULvof

Description
    vofAdvection method CUL: bounded CUL (CULbounded, the ULTIMATE-limited
    QUICKEST face value of libculSchemes) in directional sweeps.

    For each sweep s (faces normal to one axis, see directionalSweeps):

        alpha <- alpha - deltaT [div(alphaPhi_s) - c^n div(phi_s)],
        alphaPhi_s = phi_s alpha_f(CULbounded),

    with the cell indicator c^n = 1 where alpha^n >= 1/2, else 0, taken at
    the start of the step in every sweep (Weymouth & Yue 2010, JCP
    229:2853). The dilatation term makes each sweep an advection although
    phi_s alone is not divergence-free; because c^n is the same in all
    sweeps its sum is c^n div(phi), zero for a divergence-free phi, so the
    volume is kept to the divergence error of phi (round-off for a
    prescribed stream-function flux, the pressure tolerance in a solver).
    alphaPhi is the sum of the sweeps' fluxes (each face is in one sweep).

    Stable for face Courant number <= 1 per direction; with a non-uniform
    velocity the dilatation term can push alpha slightly out of [0, 1]
    above Courant 1/2 (Weymouth & Yue's bound), so keep maxAlphaCo <= 0.5.

Usage
    \verbatim
    "alpha.water.*" { method CUL; nAlphaSubCycles 1; }
    \endverbatim
    No keys of its own. Needs a Cartesian mesh (blockMesh box).

SourceFiles
    CULvof.C

\*---------------------------------------------------------------------------*/

#ifndef CULvof_H
#define CULvof_H

#include "vofAdvection.H"
#include "directionalSweeps.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class CULvof
:
    public vofAdvection
{
protected:

        directionalSweeps sweeps_;

        //- One explicit sweep of field f with flux phiS and face values from
        //  scheme, f -= deltaT [div(phiS f_f) - factor div(phiS)]; returns
        //  the face values f_f
        tmp<surfaceScalarField> sweep
        (
            volScalarField& f,
            const surfaceScalarField& phiS,
            const word& scheme,
            const scalarField& dilatationFactor
        ) const;


public:

    TypeName("CUL");

    CULvof
    (
        volScalarField& alpha1,
        const surfaceScalarField& phi,
        const volVectorField& U,
        const dictionary& dict
    );

    virtual ~CULvof() = default;

    virtual void advect();

    virtual bool conservative() const
    {
        return true;
    }
};


} // End namespace Foam

#endif

// ************************************************************************* //
