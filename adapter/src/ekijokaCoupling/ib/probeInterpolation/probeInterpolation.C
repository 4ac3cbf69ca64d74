#include "probeInterpolation.H"
#include "interpolationCellPoint.H"
#include "volPointInterpolation.H"
#include "cellPointWeight.H"
#include "tetIndices.H"
#include "pointConstraints.H"
#include "pointMesh.H"
#include "emptyPolyPatch.H"
#include "processorPolyPatch.H"
#include "globalMeshData.H"
#include "transform.H"


namespace Foam
{
namespace ekijoka
{
    defineTypeNameAndDebug(probeInterpolation, 0);
}
}


namespace
{

// pointConstraints::syncUntransformedData on a list over the points of
// globalMeshData's coupledPatch (the same steps, in the same order) instead
// of a list over all the mesh's points
template<class Type, class CombineOp>
void syncCoupledPoints
(
    const Foam::polyMesh& mesh,
    Foam::List<Type>& data,
    const CombineOp& cop
)
{
    using namespace Foam;
    const globalMeshData& gmd = mesh.globalData();
    const mapDistribute& slavesMap = gmd.globalCoPointSlavesMap();
    const labelListList& slaves = gmd.globalCoPointSlaves();

    List<Type> elems(slavesMap.constructSize());
    forAll(data, i)
    {
        elems[i] = data[i];
    }
    // the slaves' data onto their masters; combined; the result back
    slavesMap.distribute(elems, false);
    forAll(slaves, i)
    {
        Type& elem = elems[i];
        const labelList& slavePoints = slaves[i];
        forAll(slavePoints, j)
        {
            cop(elem, elems[slavePoints[j]]);
        }
        forAll(slavePoints, j)
        {
            elems[slavePoints[j]] = elem;
        }
    }
    slavesMap.reverseDistribute(elems.size(), elems, false);
    forAll(data, i)
    {
        data[i] = elems[i];
    }
}


// The tetrahedron of cell celli that holds x and the barycentric weights of
// x in it, as cellPointWeight::findTetrahedron finds them: the cell's
// tetrahedra (polyMeshTetDecomposition::cellTetIndices: its faces in order,
// the triangles of each from its base point) tried in the same order with
// the same tolerance, the nearest one if none holds x. The same tetrahedron
// and weights bit for bit, without the lists of tetrahedra cellPointWeight
// allocates for every probe. hint (face, triangle), a tetrahedron of celli
// or (-1, -1), is tried first and then set to the tetrahedron found.
void findTetrahedron
(
    const Foam::polyMesh& mesh,
    const Foam::point& x,
    const Foam::label celli,
    Foam::barycentric& weights,
    Foam::triFace& vertices,
    Foam::labelPair& hint
)
{
    using namespace Foam;
    const scalar tol = cellPointWeight::tol;
    const scalar cellVolume = mesh.cellVolumes()[celli];

    // A probe moves a fraction of a cell per coupling step: most often it
    // is still in last step's tetrahedron. Taken only when x is inside it by
    // a margin 1e7 times the search's tolerance (in every barycentric
    // weight): the tetrahedra of a cell do not overlap, so no other one can
    // then hold x within the tolerance (unless their heights differ by 1e7)
    // and the ordered search would have stopped at this one, with these
    // weights. Otherwise (a new probe, one that crossed a face, one on a
    // face) the ordered search.
    if (hint.first() >= 0)
    {
        const scalar margin = 1e7*tol;
        const tetIndices tetIs(celli, hint.first(), hint.second());
        const scalar det = tetIs.tet(mesh).pointToBarycentric(x, weights);
        if
        (
            mag(det/cellVolume) > tol
         && weights[0] > margin && weights[1] > margin
         && weights[2] > margin && weights[3] > margin
        )
        {
            vertices = tetIs.faceTriIs(mesh);
            return;
        }
    }

    const cell& cellFaces = mesh.cells()[celli];
    for (const label facei : cellFaces)
    {
        const label nPoints = mesh.faces()[facei].size();
        for (label tetPti = 1; tetPti < nPoints - 1; ++tetPti)
        {
            const tetIndices tetIs(celli, facei, tetPti);
            const scalar det = tetIs.tet(mesh).pointToBarycentric(x, weights);
            if (mag(det/cellVolume) > tol)
            {
                const scalar u = weights[0], v = weights[1], w = weights[2];
                if (u + tol > 0 && v + tol > 0 && w + tol > 0 && u + v + w < 1 + tol)
                {
                    vertices = tetIs.faceTriIs(mesh);
                    hint = labelPair(facei, tetPti);
                    return;
                }
            }
        }
    }

    // x lies just outside every tetrahedron: the nearest one
    scalar nearest = VGREAT;
    tetIndices best;
    for (const label facei : cellFaces)
    {
        const label nPoints = mesh.faces()[facei].size();
        for (label tetPti = 1; tetPti < nPoints - 1; ++tetPti)
        {
            const tetIndices tetIs(celli, facei, tetPti);
            const scalar d = tetIs.tet(mesh).nearestPoint(x).distance();
            if (d < nearest)
            {
                nearest = d;
                best = tetIs;
            }
        }
    }
    weights = best.tet(mesh).pointToBarycentric(x);
    vertices = best.faceTriIs(mesh);
    hint = labelPair(best.face(), best.tetPt());
}

} // End anonymous namespace


Foam::ekijoka::probeInterpolation::probeInterpolation(const fvMesh& mesh)
:
    mesh_(mesh),
    ready_(false),
    wholeMesh_(false),
    syncCoupled_(false)
{}


void Foam::ekijoka::probeInterpolation::setUp()
{
    ready_ = true;

    // Points on symmetry, wedge or cyclic patches get further corrections
    // in volPointInterpolation (their patch fields' evaluate, separated
    // transforms): leave those meshes to it
    bool other = false;
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (isA<emptyPolyPatch>(pp) || pp.type() == processorPolyPatch::typeName)
        {
            continue;
        }
        if (pp.coupled() || polyPatch::constraintType(pp.type()))
        {
            other = true;
        }
    }
    wholeMesh_ = returnReduce(other, orOp<bool>());
    if (wholeMesh_)
    {
        Info<< "ekijoka: immersedBoundary: the mesh has a constraint patch "
            << "other than empty and processor; the probe velocities are "
            << "interpolated through point values over the whole mesh" << endl;
        return;
    }

    // Constraints where patches meet (collective on first use)
    const pointConstraints& pcs = pointConstraints::New(pointMesh::New(mesh_));
    const labelList& constrained = pcs.patchPatchPointConstraintPoints();
    forAll(constrained, i)
    {
        constraintIndex_.insert(constrained[i], i);
    }

    // Processor-patch points: this rank's share of each, with the inverse
    // distances normalised by their sum over the ranks that hold the point
    // (volPointInterpolation::makeWeights)
    if (!Pstream::parRun()) return;
    const labelList& meshPoints = mesh_.globalData().coupledPatch().meshPoints();
    DynamicList<label> patch, source;
    DynamicList<scalar> weight;
    coupledStart_.setSize(meshPoints.size() + 1);
    scalarList sumWeights(meshPoints.size(), Zero);
    forAll(meshPoints, i)
    {
        coupledStart_[i] = weight.size();
        sources(meshPoints[i], patch, source, weight);
        for (label k = coupledStart_[i]; k < weight.size(); ++k)
        {
            sumWeights[i] += weight[k];
        }
    }
    coupledStart_.last() = weight.size();
    syncCoupledPoints(mesh_, sumWeights, plusEqOp<scalar>());
    forAll(meshPoints, i)
    {
        for (label k = coupledStart_[i]; k < coupledStart_[i + 1]; ++k)
        {
            weight[k] /= sumWeights[i];
        }
    }
    coupledPatch_.transfer(patch);
    coupledSource_.transfer(source);
    coupledWeight_.transfer(weight);
}


void Foam::ekijoka::probeInterpolation::sources
(
    const label pointi,
    DynamicList<label>& patch,
    DynamicList<label>& source,
    DynamicList<scalar>& weight
) const
{
    const point& x = mesh_.points()[pointi];
    const labelList& pointCells = mesh_.pointCells()[pointi];
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    // The faces around the point on walls and other non-coupled, non-empty
    // patches, in increasing order (that of the boundary's pointFaces);
    // each is a face of one of the point's cells
    DynamicList<label> faces(8);
    for (const label c : pointCells)
    {
        for (const label f : mesh_.cells()[c])
        {
            if (mesh_.isInternalFace(f)) continue;
            const polyPatch& pp = pbm[pbm.whichPatch(f)];
            if
            (
                !isA<emptyPolyPatch>(pp)
             && !mesh_.boundary()[pp.index()].coupled()
             && mesh_.faces()[f].found(pointi)
            )
            {
                faces.append(f);
            }
        }
    }

    if (faces.size())
    {
        // A patch point: from the patch's face values
        Foam::sort(faces);
        for (const label f : faces)
        {
            const label patchi = pbm.whichPatch(f);
            patch.append(patchi);
            source.append(f - pbm[patchi].start());
            weight.append(1.0/mag(x - mesh_.faceCentres()[f]));
        }
    }
    else
    {
        for (const label c : pointCells)
        {
            patch.append(-1);
            source.append(c);
            weight.append(1.0/mag(x - mesh_.cellCentres()[c]));
        }
    }
}


Foam::vector Foam::ekijoka::probeInterpolation::sum
(
    const volVectorField& U,
    const label start,
    const label end,
    const UList<label>& patch,
    const UList<label>& source,
    const UList<scalar>& weight
)
{
    vector value = Zero;
    for (label k = start; k < end; ++k)
    {
        if (patch[k] < 0)
        {
            value += weight[k]*U[source[k]];
        }
        else
        {
            value += weight[k]*U.boundaryField()[patch[k]][source[k]];
        }
    }
    return value;
}


Foam::label Foam::ekijoka::probeInterpolation::slot(const label pointi)
{
    if (slotOf_.empty())
    {
        slotOf_.setSize(mesh_.nPoints(), -1);
    }
    label& s = slotOf_[pointi];
    if (s < 0)
    {
        // a point of the last update (-2 - its slot then) keeps its weights
        reusedSlot_.append(s <= -2 ? -2 - s : -1);
        s = points_.size();
        points_.append(pointi);
    }
    return s;
}


void Foam::ekijoka::probeInterpolation::clear()
{
    // The points of this update become the last update's: their weights
    // serve the next one (a particle moves less than a cell per coupling
    // step, so most of its probes' points stay)
    for (const label pointi : previousPoints_)
    {
        if (slotOf_[pointi] <= -2) slotOf_[pointi] = -1;
    }
    previousPoints_.swap(points_);
    forAll(previousPoints_, s)
    {
        slotOf_[previousPoints_[s]] = -2 - s;
    }
    previousStart_.swap(start_);
    previousPatch_.swap(patch_);
    previousSource_.swap(source_);
    previousWeight_.swap(weight_);
    previousCoupled_.swap(coupled_);
    previousConstraint_.swap(constraint_);
    points_.clear();
    reusedSlot_.clear();
    probes_.clear();
    probeSlots_.clear();
}


Foam::label Foam::ekijoka::probeInterpolation::append
(
    const point& x,
    const label celli
)
{
    labelPair noHint(-1, -1);
    return append(x, celli, noHint);
}


Foam::label Foam::ekijoka::probeInterpolation::append
(
    const point& x,
    const label celli,
    labelPair& tetHint
)
{
    probes_.push_back(probe{x, celli, barycentric(Zero), triFace()});
    probe& pr = probes_.back();
    findTetrahedron(mesh_, x, celli, pr.weights, pr.vertices, tetHint);
    for (const label pointi : pr.vertices)
    {
        probeSlots_.append(slot(pointi));
    }
    return probes_.size() - 1;
}


void Foam::ekijoka::probeInterpolation::update()
{
    if (!ready_) setUp();
    if (wholeMesh_) return;

    const Map<label>* coupledPoints =
        Pstream::parRun()
      ? &mesh_.globalData().coupledPatch().meshPointMap()
      : nullptr;

    start_.clear();
    patch_.clear();
    source_.clear();
    weight_.clear();
    coupled_.clear();
    constraint_.clear();
    bool needsCoupled = false;
    forAll(points_, s)
    {
        const label pointi = points_[s];
        start_.append(weight_.size());
        const label last = reusedSlot_[s];
        if (last >= 0)
        {
            coupled_.append(previousCoupled_[last]);
            constraint_.append(previousConstraint_[last]);
            needsCoupled = needsCoupled || previousCoupled_[last] >= 0;
            for (label k = previousStart_[last]; k < previousStart_[last + 1]; ++k)
            {
                patch_.append(previousPatch_[k]);
                source_.append(previousSource_[k]);
                weight_.append(previousWeight_[k]);
            }
            continue;
        }
        const label coupled =
            coupledPoints ? coupledPoints->lookup(pointi, -1) : -1;
        coupled_.append(coupled);
        constraint_.append(constraintIndex_.lookup(pointi, -1));
        if (coupled >= 0)
        {
            // summed over the ranks in each corrector
            needsCoupled = true;
            continue;
        }
        const label first = weight_.size();
        sources(pointi, patch_, source_, weight_);
        scalar sumWeights = 0;
        for (label k = first; k < weight_.size(); ++k)
        {
            sumWeights += weight_[k];
        }
        for (label k = first; k < weight_.size(); ++k)
        {
            weight_[k] /= sumWeights;
        }
    }
    start_.append(weight_.size());
    syncCoupled_ = returnReduce(needsCoupled, orOp<bool>());

    // The last update's points not needed now are forgotten
    for (const label pointi : previousPoints_)
    {
        if (slotOf_[pointi] <= -2) slotOf_[pointi] = -1;
    }
    previousPoints_.clear();
}


void Foam::ekijoka::probeInterpolation::interpolateWholeMesh
(
    const volVectorField& U,
    vectorField& values
) const
{
    // interpolationCellPoint's own point values and sum
    tmp<pointVectorField> tUp = volPointInterpolation::New(mesh_).interpolate
    (
        U, "volPointInterpolate(" + U.name() + ')', true
    );
    const pointVectorField& Up = tUp();
    values.setSize(size());
    forAll(values, i)
    {
        const probe& pr = probes_[i];
        vector u = U[pr.cell]*pr.weights[0];
        u += Up[pr.vertices[0]]*pr.weights[1];
        u += Up[pr.vertices[1]]*pr.weights[2];
        u += Up[pr.vertices[2]]*pr.weights[3];
        values[i] = u;
    }
}


void Foam::ekijoka::probeInterpolation::interpolateReference
(
    const volVectorField& U,
    vectorField& values
) const
{
    interpolationCellPoint<vector> interp(U);
    values.setSize(size());
    forAll(values, i)
    {
        const probe& pr = probes_[i];
        values[i] = interp.interpolate(cellPointWeight(mesh_, pr.position, pr.cell));
    }
}


void Foam::ekijoka::probeInterpolation::interpolate
(
    const volVectorField& U,
    vectorField& values
) const
{
    if (wholeMesh_)
    {
        interpolateWholeMesh(U, values);
        return;
    }

    pointValues_.setSize(points_.size());
    forAll(points_, s)
    {
        if (coupled_[s] < 0)
        {
            pointValues_[s] =
                sum(U, start_[s], start_[s + 1], patch_, source_, weight_);
        }
    }
    if (syncCoupled_)
    {
        List<vector> shares(coupledStart_.size() - 1);
        forAll(shares, i)
        {
            shares[i] = sum
            (
                U, coupledStart_[i], coupledStart_[i + 1],
                coupledPatch_, coupledSource_, coupledWeight_
            );
        }
        syncCoupledPoints(mesh_, shares, plusEqOp<vector>());
        forAll(points_, s)
        {
            if (coupled_[s] >= 0) pointValues_[s] = shares[coupled_[s]];
        }
    }
    if (constraintIndex_.size())
    {
        const tensorField& constraints =
            pointConstraints::New(pointMesh::New(mesh_))
           .patchPatchPointConstraintTensors();
        forAll(points_, s)
        {
            if (constraint_[s] >= 0)
            {
                pointValues_[s] =
                    transform(constraints[constraint_[s]], pointValues_[s]);
            }
        }
    }

    // interpolationCellPoint::interpolate(cellPointWeight), term by term
    values.setSize(size());
    forAll(values, i)
    {
        const barycentric& w = probes_[i].weights;
        const label* slots = &probeSlots_[3*i];
        vector u = U[probes_[i].cell]*w[0];
        u += pointValues_[slots[0]]*w[1];
        u += pointValues_[slots[1]]*w[2];
        u += pointValues_[slots[2]]*w[3];
        values[i] = u;
    }

    if (debug)
    {
        vectorField whole;
        interpolateReference(U, whole);
        scalar largest = 0, speed = 0;
        forAll(values, i)
        {
            largest = max(largest, mag(values[i] - whole[i]));
            speed = max(speed, mag(whole[i]));
        }
        // the points of the probes by kind, for the tests to know what
        // they covered
        label nPatch = 0, nCoupled = 0;
        forAll(points_, s)
        {
            if (coupled_[s] >= 0) ++nCoupled;
            else if (start_[s + 1] > start_[s] && patch_[start_[s]] >= 0) ++nPatch;
        }
        Info<< "probeInterpolation: largest difference from "
            << "interpolationCellPoint " << returnReduce(largest, maxOp<scalar>())
            << " m/s over " << returnReduce(size(), sumOp<label>())
            << " probes (largest speed " << returnReduce(speed, maxOp<scalar>())
            << " m/s; points " << returnReduce(points_.size(), sumOp<label>())
            << ", on walls and other patches " << returnReduce(nPatch, sumOp<label>())
            << ", on processor patches " << returnReduce(nCoupled, sumOp<label>())
            << ")" << endl;
    }
}
