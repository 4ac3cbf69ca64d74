// demCoupling with exchange local (localExchange.H): each rank holds the
// particles near its cells; the owners are LIGGGHTS's; the output gathers
// every particle on the master at write times only

#include "demCoupling.H"
#include "cellLocator.H"
#include "inputError.H"
#include "boundBox.H"
#include "ListListOps.H"
#include "HashSet.H"
#include "Map.H"
#include "stepTimes.H"

namespace
{

//- The first non-empty string over the ranks, on every rank (collective)
Foam::string firstOverRanks(const Foam::string& local)
{
    using namespace Foam;
    List<string> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = local;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    for (const string& s : all)
    {
        if (!s.empty()) return s;
    }
    return string();
}

} // End anonymous namespace


Foam::vectorField Foam::ekijoka::demCoupling::byId
(
    const labelList& ids,
    const vectorField& values,
    const labelList& to
)
{
    vectorField out(to.size(), Zero);
    if (values.size() != ids.size()) return out;
    Map<label> index(2*ids.size());
    forAll(ids, i) index.insert(ids[i], i);
    forAll(to, i)
    {
        const auto iter = index.cfind(to[i]);
        if (iter.found()) out[i] = values[*iter];
    }
    return out;
}


void Foam::ekijoka::demCoupling::locateLocal(const bool atStart)
{
    owned_ = exchange_->owned();
    const cellLocator& locator = cellLocator::New(mesh_);
    DynamicList<label> outside;
    forAll(cloud_.id, i)
    {
        const point& x = cloud_.position[i];
        if (owned_[i] && locator.findCell(x) < 0 && !exchange_->inOtherRank(x))
        {
            outside.append(i);
        }
    }
    if (atStart)
    {
        // before the run: collective, as the checks are
        string where;
        if (outside.size())
        {
            const label i = outside[0];
            const boundBox& bb = mesh_.bounds();   // global, no communication
            where =
                "particle " + Foam::name(cloud_.id[i]) + " at "
              + Foam::name(cloud_.position[i]) + " is outside the mesh "
              + Foam::name(bb.min()) + " - " + Foam::name(bb.max());
        }
        where = firstOverRanks(where);
        if (!where.empty())
        {
            inputError
            (
                deckName_, "create_atoms", where,
                "place every particle inside the fluid mesh (or enlarge the mesh)"
            );
        }
        return;
    }
    label which = -1;
    const string why = checkParticles(outside, &which);
    // one flag per coupling step; the words only when a rank has some
    bool bad = !why.empty();
    reduce(bad, orOp<bool>());
    if (!bad) return;
    const string fix =
        outside.size()
      ? "keep the particles in the mesh: walls in the deck at the mesh "
        "boundary (fix wall/gran), or a larger mesh"
      : "reduce deltaT (or maxCo with adjustTimeStep) and restart from the "
        "last good state; light particles need virtualMass (IB)";
    // the first rank's words, the fix and the particle, on every rank
    const string all = firstOverRanks
    (
        why.empty() ? why
      : string(why + '\n' + fix + '\n' + Foam::name(cloud_.id[which]))
    );
    const auto cut1 = all.find('\n'), cut2 = all.rfind('\n');
    const label id = std::stol(all.substr(cut2 + 1));
    // where it was at the last good step (the same on every rank that has
    // it), described on all ranks together
    point last(GREAT, GREAT, GREAT);
    const label k = lastGoodCloud_.id.find(id);
    if (k >= 0) last = lastGoodCloud_.position[k];
    reduce(last, minOp<point>());
    string where;
    if (last.x() < GREAT)
    {
        const string cell = guards_->describeCell(last);
        if (!cell.empty()) where = ", last in " + cell;
    }
    fail(all.substr(0, cut1) + where, all.substr(cut1 + 1, cut2 - cut1 - 1));
}


void Foam::ekijoka::demCoupling::localise()
{
    if (!exchange_->local()) return;
    // The near cells reach the IB's reach outside a surface; one cell more
    // for the motion over a coupling interval (the checks before the run
    // refuse more than a cell per interval)
    const scalar reach = ib_ ? ib_->reach() : 0;
    exchange_->setHalo(reach, cellSize_);
    const labelList ids(restoredIds_.size() ? restoredIds_ : cloud_.id);
    const label newTag = cloud_.newTag;
    {
        stepTimes::scope t(times_, stepTimes::exchange);
        exchange_->receive(cloud_);
    }
    cloud_.newTag = newTag;
    if (addedDensity_ > 0) cloud_.density -= addedDensity_;
    acceleration_ = byId(ids, acceleration_, cloud_.id);
    angularAcceleration_ = byId(ids, angularAcceleration_, cloud_.id);
    virtualMassForce_ = byId(ids, virtualMassForce_, cloud_.id);
    virtualMassTorque_ = byId(ids, virtualMassTorque_, cloud_.id);
    frameForce_ = byId(ids, frameForce_, cloud_.id);
    if (addedDensity_ <= 0)
    {
        acceleration_.clear();
        angularAcceleration_.clear();
    }
    owned_ = exchange_->owned();
    restoredIds_.clear();
    Info<< "ekijoka: exchange local: each rank keeps the particles within "
        << reach + cellSize_ << " m of its cells (IB reach " << reach
        << " m and a cell for the motion); rank 0 holds " << cloud_.size()
        << " of " << dem_->nParticles() << endl;
}


void Foam::ekijoka::demCoupling::gatherCloud
(
    particleCloud& all,
    vectorField& force,
    vectorField& torque
) const
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    // the particles this rank holds in LIGGGHTS
    DynamicList<label> mine;
    forAll(cloud_.id, i)
    {
        if (owned_[i]) mine.append(i);
    }
    List<labelList> ids(nProcs);
    List<vectorField> x(nProcs), v(nProcs), w(nProcs);
    List<scalarField> r(nProcs), rho(nProcs);
    ids[me] = labelList(UIndirectList<label>(cloud_.id, mine));
    x[me] = vectorField(UIndirectList<vector>(cloud_.position, mine));
    v[me] = vectorField(UIndirectList<vector>(cloud_.velocity, mine));
    w[me] = vectorField(UIndirectList<vector>(cloud_.omega, mine));
    r[me] = scalarField(UIndirectList<scalar>(cloud_.radius, mine));
    rho[me] = scalarField(UIndirectList<scalar>(cloud_.density, mine));
    // every rank's share of the loads (without the virtual-mass term and a
    // shaken frame's inertial force)
    List<labelList> loadIds(nProcs);
    List<vectorField> F(nProcs), T(nProcs);
    loadIds[me] = cloud_.id;
    F[me] = cloud_.force;
    if (virtualMassForce_.size() == cloud_.size()) F[me] -= virtualMassForce_;
    if (frameForce_.size() == cloud_.size()) F[me] -= frameForce_;
    T[me] = cloud_.torque;
    if (virtualMassTorque_.size() == cloud_.size()) T[me] -= virtualMassTorque_;
    Pstream::gatherList(ids);
    Pstream::gatherList(x);
    Pstream::gatherList(v);
    Pstream::gatherList(w);
    Pstream::gatherList(r);
    Pstream::gatherList(rho);
    Pstream::gatherList(loadIds);
    Pstream::gatherList(F);
    Pstream::gatherList(T);
    if (!Pstream::master()) return;

    const labelList allIds(ListListOps::combine<labelList>(ids, accessOp<labelList>()));
    const vectorField allX(ListListOps::combine<vectorField>(x, accessOp<vectorField>()));
    const vectorField allV(ListListOps::combine<vectorField>(v, accessOp<vectorField>()));
    const vectorField allW(ListListOps::combine<vectorField>(w, accessOp<vectorField>()));
    const scalarField allR(ListListOps::combine<scalarField>(r, accessOp<scalarField>()));
    const scalarField allRho
    (
        ListListOps::combine<scalarField>(rho, accessOp<scalarField>())
    );
    labelList order;
    sortedOrder(allIds, order);
    all.resize(order.size());
    Map<label> index(2*order.size());
    forAll(order, i)
    {
        const label k = order[i];
        all.id[i] = allIds[k];
        all.position[i] = allX[k];
        all.velocity[i] = allV[k];
        all.omega[i] = allW[k];
        all.radius[i] = allR[k];
        all.density[i] = allRho[k];
        index.insert(allIds[k], i);
    }
    force = vectorField(all.size(), Zero);
    torque = vectorField(all.size(), Zero);
    forAll(loadIds, proci)
    {
        forAll(loadIds[proci], j)
        {
            const auto iter = index.cfind(loadIds[proci][j]);
            if (!iter.found()) continue;
            force[*iter] += F[proci][j];
            torque[*iter] += T[proci][j];
        }
    }
}


void Foam::ekijoka::demCoupling::previousFromOtherRanks
(
    labelList& ids,
    vectorField& velocity,
    vectorField& omega
) const
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const boolList& holds = exchange_->owned();
    const labelHashSet had(ids);
    DynamicList<label> missing;
    forAll(cloud_.id, i)
    {
        // one new to the run (inserted) was nowhere
        const label id = cloud_.id[i];
        if (holds[i] && id < cloud_.newTag && !had.found(id))
        {
            missing.append(id);
        }
    }
    couplingTraffic::add(sizeof(label));
    const label nMissing = returnReduce(missing.size(), sumOp<label>());
    if (nMissing == 0) return;

    List<labelList> asked(nProcs);
    asked[me] = missing;
    Pstream::gatherList(asked);
    Pstream::scatterList(asked);
    couplingTraffic::add(nMissing*sizeof(label));
    Map<label> index(2*ids.size());
    forAll(ids, j) index.insert(ids[j], j);
    List<List<scalar>> answer(nProcs), answers(nProcs);
    forAll(asked, proci)
    {
        if (proci == me) continue;
        DynamicList<scalar> rows;
        for (const label id : asked[proci])
        {
            const auto j = index.cfind(id);
            if (!j.found()) continue;
            rows.append(id);
            for (direction d = 0; d < 3; ++d) rows.append(velocity[*j][d]);
            for (direction d = 0; d < 3; ++d) rows.append(omega[*j][d]);
        }
        answer[proci].transfer(rows);
    }
    Pstream::exchange<List<scalar>, scalar>(answer, answers);
    for (const List<scalar>& rows : answer)
    {
        couplingTraffic::counter().sent += rows.size()*sizeof(scalar);
    }
    // every rank that had it had the same LIGGGHTS values: the first
    labelHashSet got;
    DynamicList<label> newIds;
    DynamicList<vector> newV, newOmega;
    for (const List<scalar>& rows : answers)
    {
        couplingTraffic::counter().received += rows.size()*sizeof(scalar);
        for (label k = 0; k + 6 < rows.size(); k += 7)
        {
            if (!got.insert(label(rows[k]))) continue;
            newIds.append(label(rows[k]));
            newV.append(vector(rows[k + 1], rows[k + 2], rows[k + 3]));
            newOmega.append(vector(rows[k + 4], rows[k + 5], rows[k + 6]));
        }
    }
    ids.append(newIds);
    velocity.append(newV);
    omega.append(newOmega);
}
