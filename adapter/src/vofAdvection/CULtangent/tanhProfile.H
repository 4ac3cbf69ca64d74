/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::tanhProfile

Description
    The planar tanh profile of one Cartesian cell, in the cell's unit
    coordinates X in [0, 1]^D (D = the solved directions):

        H(X) = 1/2 [1 + tanh(beta (n . (X - 1/2) + d))],

    with n the unit interface normal (towards phase 1) in these
    coordinates, beta the sharpness (the jump from 0.12 to 0.88 takes 2/beta
    cell widths along n) and d the offset that gives the cell its volume
    fraction, integral of H over the cell = alpha: the multi-dimensional
    THINC profile of Ii et al. (2012, JCP 231:2328); the 1-D THINC of Xiao,
    Honma & Kono (2005) is its D = 1 case (x~ = 1/2 - d for n = 1).

    Integrals over a box [lo, hi] inside the cell are analytic along the
    direction k of the largest |n_k| (|n_k| >= 1/sqrt(D), so no division by a
    small number),

        int_lo^hi H dX_k = (hi - lo)/2
          + [ln cosh(beta n_k hi + B) - ln cosh(beta n_k lo + B)]/(2 beta n_k),

    and by Gauss-Legendre quadrature (nGauss points each) along the others.
    The same rule is used for d and for the fluxes, so a flux is the
    integral of the very profile that holds alpha.

    d is found by Newton's method on the box integral of the whole cell,
    started from the exact d of the 1-D profile along k and safeguarded by
    bisection (the integral grows monotonically with d), to 1e-15 in
    alpha. Of two directions whose |n| agree to 1e-9 the first is k, so a
    diagonal normal gets the same rule whatever its round-off (a 3-D mesh
    then gives the 2-D field layer by layer, test_vof_thinc.py).

SourceFiles
    tanhProfile.C

\*---------------------------------------------------------------------------*/

#ifndef tanhProfile_H
#define tanhProfile_H

#include "vector.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class tanhProfile
{
    // Private Data

        //- The solved directions (2 or 3; the others are not integrated)
        FixedList<direction, 3> dirs_;
        label nDirs_;

        scalar beta_;

        //- Gauss-Legendre points and weights on [0, 1]
        FixedList<scalar, 3> x_;
        FixedList<scalar, 3> w_;
        label nGauss_;


public:

    //- solutionD: the mesh's (1 solved, -1 empty); nGauss (points per tangential direction) in 1..3
    tanhProfile
    (
        const Vector<label>& solutionD,
        const scalar beta,
        const label nGauss
    );


    // Member Functions

        scalar beta() const
        {
            return beta_;
        }

        //- Integral of H over the box [lo, hi] (unit cell coordinates);
        //  with dIdd, also its derivative in d
        scalar integral
        (
            const vector& n,
            const scalar d,
            const vector& lo,
            const vector& hi,
            scalar* dIdd = nullptr
        ) const;

        //- The offset d that makes the cell average alpha (0 < alpha < 1)
        scalar offset(const vector& n, const scalar alpha) const;
};


} // End namespace Foam

#endif

// ************************************************************************* //
