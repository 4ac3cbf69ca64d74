/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::CULtangentVof

Description
    vofAdvection method CULtangent: the seed's sharp interface. alpha is
    mapped to H = tan(pi (alpha_c - 1/2)), alpha_c = alpha clipped to
    [delta, 1 - delta] with delta = epsilon/2 (so |H| <= cot(pi epsilon/2),
    63.7 for epsilon = 0.01; Yabe & Xiao 1993, J. Phys. Soc. Jpn 62:2537).
    H obeys the advective equation dH/dt + U & grad(H) = 0; it is advanced
    with plain CUL (unlimited: H is smooth where alpha is a tanh-like
    profile, which is why the interface stays sharp) in directional sweeps,

        H <- H - deltaT [div(phi_s, H) - H div(phi_s)]   (H before the sweep),

    then |H| is clipped to cot(pi epsilon/2) and alpha = 1/2 + atan(H)/pi.

    H is the state: it is kept from step to step, and recomputed from alpha
    only in cells where alpha was changed from outside (a PIMPLE iteration
    resetting alpha, the first step) or by the volume correction. Mapping
    the sharp alpha back and forth every step instead would lose the small
    values at the leading edge of a moving step and freeze the interface
    at low Courant numbers.

    Clipping: where |H| reaches its bound, alpha is set to 0 or 1 (it is
    within epsilon/2 of them); elsewhere alpha keeps its value from H.

    Volume correction (volumeCorrection yes, default). The transformed
    update is not conservative (thin features lose volume, the clipping
    adds or removes some). After each step the volume is put back to
    V* = V^n - deltaT sum_boundary(alphaPhi): the difference dV = V* - V is
    spread over the interface cells in proportion to w = alpha (1 - alpha),
    alpha += k w with k = dV/sum(w V): the partial cells fill or drain, which
    moves the interface a little along its normal where it is, and the pure
    cells are left alone. |k| <= 1 keeps alpha in [0, 1]; a larger k is
    applied in up to 20 passes. If no partial cell is left (a sharp step),
    the band of cells that differ from a face neighbour takes it, in
    proportion to its room (1 - alpha to add, alpha to remove). H is then
    recomputed in the corrected cells. Cost: O(cells) and two global sums
    per pass (measured in the README). With no band at all (all
    0 or all 1) nothing can be corrected and a warning is printed.

    alphaPhi (for rhoPhi) is the flux of the face value 1/2 + atan(H_f)/pi,
    with H_f the CUL face value of H in each sweep. It is not the flux that
    changed alpha, so rho and rhoPhi are not exactly consistent
    (METHODS.md §2); a solver adds interFoam's continuity-error term.

Usage
    \verbatim
    "alpha.water.*"
    {
        method            CULtangent;
        epsilon           0.01;       // clip width
        volumeCorrection  yes;
    }
    \endverbatim

    \table
        Property         | Description                     | Type   | Required | Default
        epsilon          | clip width (0 < epsilon < 0.5)  | scalar | no       | 0.01
        volumeCorrection | restore the volume each step    | Switch | no       | yes
    \endtable

SourceFiles
    CULtangentVof.C

\*---------------------------------------------------------------------------*/

#ifndef CULtangentVof_H
#define CULtangentVof_H

#include "CULvof.H"
#include "Switch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class CULtangentVof
:
    public CULvof
{
    // Private Data

        scalar epsilon_;

        Switch volumeCorrection_;

        //- The transformed field (alpha1's patch types), kept between steps
        volScalarField H_;

        //- alpha1 as the last advect() left it (to see outside changes)
        scalarField alphaOut_;

        //- Volume added by the last correction (diagnostics)
        scalar lastCorrection_;


    // Private Member Functions

        //- H = tan(pi (clip(alpha) - 1/2))
        tmp<scalarField> toH(const scalarField& alpha) const;

        //- alpha = 1/2 + atan(H)/pi
        static tmp<scalarField> toAlpha(const scalarField& H);

        //- Put the volume back to target (see Description)
        void correctVolume(const scalar target);


public:

    TypeName("CULtangent");

    CULtangentVof
    (
        volScalarField& alpha1,
        const surfaceScalarField& phi,
        const volVectorField& U,
        const dictionary& dict
    );

    virtual ~CULtangentVof() = default;

    virtual void advect();

    virtual bool conservative() const
    {
        return volumeCorrection_;
    }

    scalar lastCorrection() const
    {
        return lastCorrection_;
    }
};


} // End namespace Foam

#endif

// ************************************************************************* //
