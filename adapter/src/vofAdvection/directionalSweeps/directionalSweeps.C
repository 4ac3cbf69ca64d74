/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "directionalSweeps.H"
#include "emptyFvPatch.H"
#include "inputError.H"
#include "ListOps.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::directionalSweeps::directionalSweeps
(
    const fvMesh& mesh,
    const string& who
)
:
    masks_(),
    nCalls_(0)
{
    // A Cartesian face normal is along an axis up to round-off
    const scalar alignTol = 1e-6;
    const surfaceVectorField nf(mesh.Sf()/mesh.magSf());
    surfaceScalarField covered
    (
        IOobject("sweepCovered", mesh.time().timeName(), mesh),
        mesh,
        dimensionedScalar(dimless, Zero)
    );
    const char* axisNames = "xyz";

    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (mesh.solutionD()[d] != 1)
        {
            continue;  // empty direction: no flux
        }
        masks_.append
        (
            new surfaceScalarField
            (
                word("sweep") + axisNames[d],
                pos0(mag(nf.component(d)) - (1 - alignTol))
            )
        );
        covered += masks_.last();
    }

    // Every internal face and every non-empty boundary face in one sweep
    bool unaligned = min(covered.primitiveField()) < 0.5;
    forAll(mesh.boundary(), patchi)
    {
        if
        (
            !isA<emptyFvPatch>(mesh.boundary()[patchi])
         && covered.boundaryField()[patchi].size()
         && min(covered.boundaryField()[patchi]) < 0.5
        )
        {
            unaligned = true;
        }
    }
    if (returnReduce(unaligned, orOp<bool>()))
    {
        ekijoka::inputError
        (
            "constant/polyMesh", who,
            "a face has a normal along no axis (directional sweeps need a"
            " Cartesian mesh)",
            "use a blockMesh box mesh, or method MULES or isoAdvector"
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::labelList Foam::directionalSweeps::order()
{
    labelList s(identity(size()));
    if (nCalls_++ % 2 == 1)
    {
        Foam::reverse(s);
    }
    return s;
}


Foam::tmp<Foam::surfaceScalarField> Foam::directionalSweeps::flux
(
    const surfaceScalarField& phi,
    const label s
) const
{
    return phi*masks_[s];
}


// ************************************************************************* //
