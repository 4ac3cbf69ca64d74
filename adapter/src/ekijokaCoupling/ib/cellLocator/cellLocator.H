/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::cellLocator

Description
    Finds this rank's cells near a point by a uniform grid of bins over the
    cell centres, built once per mesh (a MeshObject, rebuilt when the points
    move). The coupling asks two questions every coupling step, for every
    particle: which cells have their centre within reach of it (the IB's
    near cells), and which cell holds a point (a particle centre, a probe).
    The mesh's own octree answers both in O(log C) per cell, recomputing
    each candidate cell's bounding box, and its findCell decomposes cells
    into tetrahedra: on the 315-particle block those searches were two
    thirds of the coupled step. A bin no smaller than the largest cell holds
    the centre of any cell that contains a point of it or of its
    neighbours, so both answers take O(cells near the particle).

    findCell returns the cell whose faces enclose the point (the face-plane
    test of primitiveMesh::pointInCell), trying candidates by distance of
    their centre; on a face shared by two cells either may be returned.

SourceFiles
    cellLocator.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_cellLocator_H
#define ekijoka_cellLocator_H

#include "fvMesh.H"
#include "MeshObject.H"
#include "boundBox.H"
#include "labelVector.H"

namespace Foam
{
namespace ekijoka
{

class cellLocator
:
    public MeshObject<fvMesh, MoveableMeshObject, cellLocator>
{
    // Private data

        boundBox bins_;         //!< box covered by the bins
        vector binSize_;
        labelVector nBins_;
        labelList binStart_;    //!< per bin: first entry in binCells_
        labelList binCells_;    //!< cells, sorted by bin


    // Private member functions

        void build();

        //- Bin coordinate of x along direction d, clamped to the grid
        label coordinate(const scalar x, const direction d) const;

        label binIndex(const label i, const label j, const label k) const
        {
            return i + nBins_.x()*(j + nBins_.y()*k);
        }

public:

    TypeName("ekijokaCellLocator");

    explicit cellLocator(const fvMesh& mesh);


    // Member functions

        //- Append the cells whose centre lies in bb (each once)
        void centresInBox(const boundBox& bb, DynamicList<label>& cells) const;

        //- The cell of this rank that holds p, or -1
        label findCell(const point& p) const;

        //- The same, trying cell hint first (-1: none): a point that moved
        //  a little since it was found there (a particle's probe from one
        //  coupling step to the next) is most often still in it
        label findCell(const point& p, const label hint) const;

        //- Rebuild for moved points
        virtual bool movePoints();
};

} // End namespace ekijoka
} // End namespace Foam

#endif
