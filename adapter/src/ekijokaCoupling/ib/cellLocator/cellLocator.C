#include "cellLocator.H"

namespace Foam
{
namespace ekijoka
{
    defineTypeNameAndDebug(cellLocator, 0);
}
}


Foam::ekijoka::cellLocator::cellLocator(const fvMesh& mesh)
:
    MeshObject<fvMesh, Foam::MoveableMeshObject, cellLocator>(mesh)
{
    build();
}


void Foam::ekijoka::cellLocator::build()
{
    const fvMesh& mesh = mesh_;
    const pointField& pts = mesh.points();
    const vectorField& C = mesh.cellCentres();

    // Bins as large as the largest cell in each direction: then the centre
    // of the cell that holds a point lies in the point's bin or next to it
    vector extent(Zero);
    bins_ = boundBox::invertedBox;
    forAll(C, c)
    {
        boundBox cb;
        for (const label pi : mesh.cellPoints(c)) cb.add(pts[pi]);
        extent = max(extent, cb.span());
        bins_.add(cb);
    }
    if (C.empty())
    {
        bins_ = boundBox(Zero, Zero);
        extent = vector::one;
    }
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        const scalar span = bins_.span()[d];
        nBins_[d] = max(label(1), label(span/max(extent[d], VSMALL)));
        binSize_[d] = max(span/nBins_[d], VSMALL);
    }

    const label nBins = nBins_.x()*nBins_.y()*nBins_.z();
    labelList binOf(C.size());
    binStart_.setSize(nBins + 1);
    binStart_ = 0;
    forAll(C, c)
    {
        binOf[c] = binIndex
        (
            coordinate(C[c].x(), 0), coordinate(C[c].y(), 1), coordinate(C[c].z(), 2)
        );
        ++binStart_[binOf[c] + 1];
    }
    for (label b = 0; b < nBins; ++b) binStart_[b + 1] += binStart_[b];
    labelList next(SubList<label>(binStart_, nBins));
    binCells_.setSize(C.size());
    forAll(C, c)
    {
        binCells_[next[binOf[c]]++] = c;
    }
}


Foam::label Foam::ekijoka::cellLocator::coordinate
(
    const scalar x,
    const direction d
) const
{
    const label i = label(std::floor((x - bins_.min()[d])/binSize_[d]));
    return min(max(i, label(0)), nBins_[d] - 1);
}


void Foam::ekijoka::cellLocator::centresInBox
(
    const boundBox& bb,
    DynamicList<label>& cells
) const
{
    if (!bins_.overlaps(bb)) return;
    const vectorField& C = mesh_.cellCentres();
    const label i0 = coordinate(bb.min().x(), 0), i1 = coordinate(bb.max().x(), 0);
    const label j0 = coordinate(bb.min().y(), 1), j1 = coordinate(bb.max().y(), 1);
    const label k0 = coordinate(bb.min().z(), 2), k1 = coordinate(bb.max().z(), 2);
    for (label k = k0; k <= k1; ++k)
    {
        for (label j = j0; j <= j1; ++j)
        {
            for (label i = i0; i <= i1; ++i)
            {
                const label b = binIndex(i, j, k);
                for (label e = binStart_[b]; e < binStart_[b + 1]; ++e)
                {
                    const label c = binCells_[e];
                    if (bb.contains(C[c])) cells.append(c);
                }
            }
        }
    }
}


Foam::label Foam::ekijoka::cellLocator::findCell(const point& p) const
{
    if (!bins_.contains(p)) return -1;
    const vectorField& C = mesh_.cellCentres();
    const label i = coordinate(p.x(), 0);
    const label j = coordinate(p.y(), 1);
    const label k = coordinate(p.z(), 2);

    // Candidates from the 3 x 3 x 3 bins around p, nearest centre first
    DynamicList<label, 64> near;
    DynamicList<scalar, 64> dist;
    for (label kk = max(k - 1, label(0)); kk <= min(k + 1, nBins_.z() - 1); ++kk)
    {
        for (label jj = max(j - 1, label(0)); jj <= min(j + 1, nBins_.y() - 1); ++jj)
        {
            for (label ii = max(i - 1, label(0)); ii <= min(i + 1, nBins_.x() - 1); ++ii)
            {
                const label b = binIndex(ii, jj, kk);
                for (label e = binStart_[b]; e < binStart_[b + 1]; ++e)
                {
                    near.append(binCells_[e]);
                    dist.append(magSqr(C[binCells_[e]] - p));
                }
            }
        }
    }
    // a few candidates at most: selection by nearest is cheaper than a sort
    for (label n = 0; n < near.size(); ++n)
    {
        label best = n;
        for (label m = n + 1; m < near.size(); ++m)
        {
            if (dist[m] < dist[best]) best = m;
        }
        std::swap(near[n], near[best]);
        std::swap(dist[n], dist[best]);
        if (mesh_.pointInCell(p, near[n], polyMesh::FACE_PLANES)) return near[n];
    }
    return -1;
}


Foam::label Foam::ekijoka::cellLocator::findCell
(
    const point& p,
    const label hint
) const
{
    if (hint >= 0 && mesh_.pointInCell(p, hint, polyMesh::FACE_PLANES))
    {
        return hint;
    }
    return findCell(p);
}


bool Foam::ekijoka::cellLocator::movePoints()
{
    build();
    return true;
}
