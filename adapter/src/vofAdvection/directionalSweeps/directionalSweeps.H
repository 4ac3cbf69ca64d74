/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::directionalSweeps

Description
    The faces of a Cartesian (blockMesh box) mesh grouped by normal
    direction, for dimensionally split explicit advection: sweep s uses the
    flux on the faces normal to the s-th solved axis only, so that each sweep
    is the exact 1-D CUL scheme (stable for Courant <= 1 per direction; the
    unsplit sum of 1-D QUICKEST operators grows for oblique flow, see
    culSchemes/CUL/CUL.H). The order alternates every call of order() (x y z,
    then z y x), which makes the splitting second order.

    A face with a normal along no axis (other than on empty patches) is an
    input error: the sweeps are only defined for Cartesian meshes.

SourceFiles
    directionalSweeps.C

\*---------------------------------------------------------------------------*/

#ifndef directionalSweeps_H
#define directionalSweeps_H

#include "surfaceFields.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class directionalSweeps
{
    // Private Data

        //- 1 on the faces normal to the sweep's axis, 0 elsewhere
        PtrList<surfaceScalarField> masks_;

        //- Number of orders handed out (the parity alternates the order)
        label nCalls_;


public:

    //- Build the masks; `who` names the user of the sweeps in errors
    directionalSweeps(const fvMesh& mesh, const string& who);


    // Member Functions

        label size() const
        {
            return masks_.size();
        }

        //- The sweep indices of the next step (alternating order)
        labelList order();

        //- phi on the faces of sweep s, zero elsewhere
        tmp<surfaceScalarField> flux
        (
            const surfaceScalarField& phi,
            const label s
        ) const;
};


} // End namespace Foam

#endif

// ************************************************************************* //
