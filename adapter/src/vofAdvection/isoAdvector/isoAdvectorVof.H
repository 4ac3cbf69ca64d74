/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::isoAdvectorVof

Description
    vofAdvection method isoAdvector: OpenFOAM v1912's own isoAdvection class
    (src/finiteVolume/fvMatrices/solvers/isoAdvection; Roenby, Bredmose &
    Jasak 2016, R. Soc. Open Sci. 3:160405), called as interIsoFoam's
    alphaEqn.H calls it. Geometric: iso-surfaces of the vertex-interpolated
    alpha cut the cells, the face fluxes are the time-integrated submerged
    face areas. Conservative and sharp on any mesh.

    alphaPhi is isoAdvection's dVf/deltaT (its getRhoPhi with densities 1
    and 0). isoAdvection's non-conservative bounding (clip, snapTol) is its
    own and on by default (clip yes).

Usage
    \verbatim
    "alpha.water.*"
    {
        method       isoAdvector;
        isoFaceTol   1e-8;
        surfCellTol  1e-8;
        nAlphaBounds 3;
        snapTol      1e-12;
        clip         true;
    }
    \endverbatim
    The keys are isoAdvection's (see its header); none is required. The
    mesh must be static (the relative-velocity handling of interIsoFoam for
    moving meshes is not done here).

SourceFiles
    isoAdvectorVof.C

\*---------------------------------------------------------------------------*/

#ifndef isoAdvectorVof_H
#define isoAdvectorVof_H

#include "vofAdvection.H"
#include "isoAdvection.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class isoAdvectorVof
:
    public vofAdvection
{
    // Private Data

        isoAdvection advector_;


public:

    TypeName("isoAdvector");

    isoAdvectorVof
    (
        volScalarField& alpha1,
        const surfaceScalarField& phi,
        const volVectorField& U,
        const dictionary& dict
    );

    virtual ~isoAdvectorVof() = default;

    virtual void advect();

    virtual bool conservative() const
    {
        return true;
    }
};


} // End namespace Foam

#endif

// ************************************************************************* //
