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

    and mapped back, alpha = 1/2 + atan(H)/pi, which is in (0, 1) for any H.

    Clipping: alpha within epsilon of 0 or 1 is set to 0 or 1. Without it
    the cubic's ripples in H (|H| well below cot(pi epsilon/2) next to the
    interface) would leave a mist of alpha ~ 1e-3 around the interface.

    Volume correction (volumeCorrection yes, default). The transformed
    update is not conservative (thin features lose volume, the clipping
    adds or removes some). After each step the volume is put back to
    V* = V^n - deltaT sum_boundary(alphaPhi): the difference dV = V* - V is
    spread over the interface band (the cells that differ from a face
    neighbour, on both sides of even a sharp step) in proportion to the
    room each has, w = 1 - alpha to add volume, w = alpha to remove it:
    alpha += k w with k = dV/sum(w V). This moves the interface a little
    along its normal where it is and leaves the pure cells away from it
    alone; |k| <= 1 keeps alpha in [0, 1], a larger k is applied in up to 5
    passes (the band grows by a cell each). Cost: O(cells), one snGrad and
    two global sums per pass (measured in the README). With no band (all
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

        //- The transformed field (alpha1's patch types)
        volScalarField H_;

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
