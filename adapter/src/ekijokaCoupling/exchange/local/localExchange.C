#include "localExchange.H"
#include "addToRunTimeSelectionTable.H"
#include "library_cfd_coupling.h"
#include "stepTimes.H"
#include "SubList.H"
#include "HashSet.H"
#include "ListOps.H"
#include "IFstream.H"
#include "labelVector.H"
#include "lammps.h"
#include "atom.h"
#include "modify.h"
#include "fix.h"

namespace Foam
{
namespace ekijoka
{
    defineTypeNameAndDebug(localExchange, 0);
    addToRunTimeSelectionTable(particleExchange, localExchange, driver);
}
}


namespace
{

// A particle as sent: tag, x, v, omega, radius, density
constexpr Foam::label rowSize = 12;
// A load as sent back: tag, force, torque
constexpr Foam::label loadSize = 7;

LAMMPS_NS::LAMMPS* lammps(void* handle)
{
    return static_cast<LAMMPS_NS::LAMMPS*>(handle);
}

//- Bytes of the per-rank buffers, without this rank's own
double payload(const Foam::List<Foam::List<Foam::scalar>>& bufs)
{
    double n = 0;
    forAll(bufs, proci)
    {
        if (proci != Foam::Pstream::myProcNo()) n += bufs[proci].size();
    }
    return n*sizeof(Foam::scalar);
}

} // End anonymous namespace


bool Foam::ekijoka::localExchange::reaches
(
    const point& x,
    const scalar r,
    const scalar reach,
    const label proci
) const
{
    const boundBox& bb = rankBoxes_[proci];
    const scalar e = r + reach;
    for (direction d = 0; d < 3; ++d)
    {
        if (x[d] + e < bb.min()[d] || x[d] - e > bb.max()[d]) return false;
    }
    return true;
}


bool Foam::ekijoka::localExchange::inOtherRank(const point& p) const
{
    forAll(rankBoxes_, proci)
    {
        if (proci != Pstream::myProcNo() && rankBoxes_[proci].contains(p))
        {
            return true;
        }
    }
    return false;
}


void Foam::ekijoka::localExchange::setHalo
(
    const scalar reach,
    const scalar margin
)
{
    halo_ = reach;
    margin_ = margin;
    // another halo (the start: from every particle to the near ones, before
    // the IB has found any cells): none has to be kept
    keptIds_.clear();
    keptPositions_.clear();
    keptRadii_.clear();
}


void Foam::ekijoka::localExchange::ownRows
(
    DynamicList<scalar>& rows,
    const labelHashSet* wanted
) const
{
    const LAMMPS_NS::Atom* atom = lammps(dem_.handle())->atom;
    const label n = atom->nlocal;
    rows.reserve(rows.size() + rowSize*n);
    for (label i = 0; i < n; ++i)
    {
        if (wanted && !wanted->found(atom->tag[i])) continue;
        rows.append(atom->tag[i]);
        for (direction d = 0; d < 3; ++d) rows.append(atom->x[i][d]);
        for (direction d = 0; d < 3; ++d) rows.append(atom->v[i][d]);
        for (direction d = 0; d < 3; ++d) rows.append(atom->omega[i][d]);
        rows.append(atom->radius[i]);
        rows.append(atom->density[i]);
    }
}


void Foam::ekijoka::localExchange::receive(particleCloud& cloud)
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const label maxTag = liggghts_get_maxtag(dem_.handle());
    cloud.newTag = previousMaxTag_ + 1;
    previousMaxTag_ = maxTag;

    // This rank's own atoms, and those of the others that reach its cells
    DynamicList<scalar> own;
    ownRows(own, nullptr);
    List<List<scalar>> received(nProcs);
    if (Pstream::parRun())
    {
        List<DynamicList<scalar>> out(nProcs);
        for (label k = 0; k < own.size(); k += rowSize)
        {
            const point x(own[k + 1], own[k + 2], own[k + 3]);
            for (label proci = 0; proci < nProcs; ++proci)
            {
                if (proci != me && reaches(x, own[k + 10], halo_ + margin_, proci))
                {
                    out[proci].append(SubList<scalar>(own, rowSize, k));
                }
            }
        }
        List<List<scalar>> sendBufs(nProcs);
        forAll(out, proci) sendBufs[proci].transfer(out[proci]);
        Pstream::exchange<List<scalar>, scalar>(sendBufs, received);
        couplingTraffic::counter().sent += payload(sendBufs) + nProcs*sizeof(label);
        couplingTraffic::counter().received +=
            payload(received) + nProcs*sizeof(label);
    }

    // A particle that may have had cells here at the last receive and did
    // not come has moved past the margin (or was deleted): ask for it by tag
    labelHashSet got;
    for (label k = 0; k < own.size(); k += rowSize) got.insert(label(own[k]));
    for (const List<scalar>& rows : received)
    {
        for (label k = 0; k < rows.size(); k += rowSize) got.insert(label(rows[k]));
    }
    DynamicList<label> missing;
    for (const label id : keptIds_)
    {
        if (!got.found(id)) missing.append(id);
    }
    List<List<scalar>> answers(nProcs);
    if (Pstream::parRun() && returnReduce(missing.size(), sumOp<label>()) > 0)
    {
        List<labelList> asked(nProcs);
        asked[me] = missing;
        Pstream::gatherList(asked);
        Pstream::scatterList(asked);
        List<List<scalar>> answer(nProcs);
        forAll(asked, proci)
        {
            if (proci == me || asked[proci].empty()) continue;
            const labelHashSet wanted(asked[proci]);
            DynamicList<scalar> rows;
            ownRows(rows, &wanted);
            answer[proci].transfer(rows);
        }
        Pstream::exchange<List<scalar>, scalar>(answer, answers);
        for (const List<scalar>& rows : answers) fetched_ += rows.size()/rowSize;
    }

    // Into the cloud, ordered by tag; a particle's load stays with it (it
    // is output at write times)
    DynamicList<const scalar*> rowOf;
    DynamicList<label> rankOf;
    DynamicList<label> tags;
    auto add = [&](const List<scalar>& rows, const label proci)
    {
        for (label k = 0; k < rows.size(); k += rowSize)
        {
            rowOf.append(rows.cdata() + k);
            rankOf.append(proci);
            tags.append(label(rows[k]));
        }
    };
    add(own, me);
    forAll(received, proci) add(received[proci], proci);
    forAll(answers, proci) add(answers[proci], proci);
    labelList order;
    sortedOrder(tags, order);

    Map<label> previous(2*cloud.size());
    forAll(cloud.id, i) previous.insert(cloud.id[i], i);
    const vectorField force(cloud.force), torque(cloud.torque);
    cloud.resize(order.size());
    owned_.setSize(order.size());
    ownerRank_.setSize(order.size());
    keptIds_.clear();
    keptPositions_.clear();
    keptRadii_.clear();
    DynamicList<label> keptIds;
    DynamicList<point> keptPositions;
    DynamicList<scalar> keptRadii;
    forAll(order, i)
    {
        const scalar* row = rowOf[order[i]];
        cloud.id[i] = label(row[0]);
        cloud.position[i] = vector(row[1], row[2], row[3]);
        cloud.velocity[i] = vector(row[4], row[5], row[6]);
        cloud.omega[i] = vector(row[7], row[8], row[9]);
        cloud.radius[i] = row[10];
        cloud.density[i] = row[11];
        ownerRank_[i] = rankOf[order[i]];
        owned_[i] = (ownerRank_[i] == me);
        const auto iter = previous.cfind(cloud.id[i]);
        if (iter.found())
        {
            cloud.force[i] = force[*iter];
            cloud.torque[i] = torque[*iter];
        }
        // may have cells here: must come again at the next receive
        if (reaches(cloud.position[i], cloud.radius[i], halo_, me))
        {
            keptIds.append(cloud.id[i]);
            keptPositions.append(cloud.position[i]);
            keptRadii.append(cloud.radius[i]);
        }
    }
    keptIds_.transfer(keptIds);
    keptPositions_.transfer(keptPositions);
    keptRadii_.transfer(keptRadii);
}


void Foam::ekijoka::localExchange::send(const particleCloud& cloud)
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    void* lmp = dem_.handle();
    LAMMPS_NS::Atom* atom = lammps(lmp)->atom;
    double** drag = dem_.loadArray("dragforce");
    double** hdtorque = dem_.loadArray("hdtorque");
    const label nLocal = atom->nlocal;
    for (label i = 0; i < nLocal; ++i)
    {
        for (direction d = 0; d < 3; ++d)
        {
            drag[i][d] = 0;
            hdtorque[i][d] = 0;
        }
    }
    // A load whose particle LIGGGHTS no longer holds here (a command that
    // migrates atoms ran since the last receive: write_restart at a write
    // time) is an orphan, handed to every rank below
    DynamicList<scalar> orphans;
    auto addLoad = [&](const label id, const scalar* F, const scalar* T)
    {
        const label m = atom->map(id);
        if (m < 0 || m >= nLocal)
        {
            orphans.append(id);
            for (direction d = 0; d < 3; ++d) orphans.append(F[d]);
            for (direction d = 0; d < 3; ++d) orphans.append(T[d]);
            return;
        }
        for (direction d = 0; d < 3; ++d)
        {
            drag[m][d] += F[d];
            hdtorque[m][d] += T[d];
        }
    };

    // The shares of this rank: its own particles' at once, the others' to
    // the rank that holds them (a particle without load here sends nothing)
    List<DynamicList<scalar>> out(nProcs);
    forAll(cloud.id, i)
    {
        if (cloud.force[i] == vector::zero && cloud.torque[i] == vector::zero)
        {
            continue;
        }
        if (owned_[i])
        {
            addLoad(cloud.id[i], cloud.force[i].cdata(), cloud.torque[i].cdata());
            continue;
        }
        DynamicList<scalar>& rows = out[ownerRank_[i]];
        rows.append(cloud.id[i]);
        for (direction d = 0; d < 3; ++d) rows.append(cloud.force[i][d]);
        for (direction d = 0; d < 3; ++d) rows.append(cloud.torque[i][d]);
    }
    if (!Pstream::parRun())
    {
        if (orphans.size())
        {
            FatalErrorInFunction
                << "particle " << label(orphans[0]) << " is not in LIGGGHTS"
                << Foam::exit(Foam::FatalError);
        }
        ++couplingTraffic::counter().couplingSteps;
        return;
    }
    List<List<scalar>> sendBufs(nProcs), received(nProcs);
    forAll(out, proci) sendBufs[proci].transfer(out[proci]);
    Pstream::exchange<List<scalar>, scalar>(sendBufs, received);
    couplingTraffic::counter().sent += payload(sendBufs) + nProcs*sizeof(label);
    couplingTraffic::counter().received += payload(received) + nProcs*sizeof(label);
    // summed in rank order: the same on any run of this decomposition
    forAll(received, proci)
    {
        const List<scalar>& rows = received[proci];
        for (label k = 0; k < rows.size(); k += loadSize)
        {
            addLoad(label(rows[k]), rows.cdata() + k + 1, rows.cdata() + k + 4);
        }
    }

    // Orphans (rare: one flag per coupling step) go to every rank; the one
    // that holds the particle now adds the load
    const label nOrphans = returnReduce(orphans.size()/loadSize, sumOp<label>());
    couplingTraffic::add(sizeof(label));
    if (nOrphans > 0)
    {
        List<List<scalar>> all(nProcs);
        all[me] = orphans;
        Pstream::gatherList(all);
        Pstream::scatterList(all);
        orphans.clear();
        label placed = 0;
        forAll(all, proci)
        {
            const List<scalar>& rows = all[proci];
            for (label k = 0; k < rows.size(); k += loadSize)
            {
                const label m = atom->map(label(rows[k]));
                if (m < 0 || m >= nLocal) continue;
                addLoad(label(rows[k]), rows.cdata() + k + 1, rows.cdata() + k + 4);
                ++placed;
            }
        }
        if (returnReduce(placed, sumOp<label>()) != nOrphans)
        {
            FatalErrorInFunction
                << "a load's particle is held by no rank in LIGGGHTS (deleted "
                << "since the last receive?)" << Foam::exit(Foam::FatalError);
        }
    }
    ++couplingTraffic::counter().couplingSteps;
}


void Foam::ekijoka::localExchange::sumShares
(
    const particleCloud& cloud,
    scalarField& values
) const
{
    if (!Pstream::parRun()) return;
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();

    // A share of a particle another rank holds goes to that rank as (tag,
    // share); a particle without a share here sends nothing
    List<DynamicList<scalar>> out(nProcs);
    List<DynamicList<label>> sentFrom(nProcs);
    forAll(cloud.id, i)
    {
        if (owned_[i] || values[i] == 0) continue;
        const label proci = ownerRank_[i];
        out[proci].append(cloud.id[i]);
        out[proci].append(values[i]);
        sentFrom[proci].append(i);
    }
    List<List<scalar>> sendBufs(nProcs), received(nProcs);
    forAll(out, proci) sendBufs[proci].transfer(out[proci]);
    Pstream::exchange<List<scalar>, scalar>(sendBufs, received);
    couplingTraffic::counter().sent += payload(sendBufs) + nProcs*sizeof(label);
    couplingTraffic::counter().received +=
        payload(received) + nProcs*sizeof(label);

    // The holder sums in rank order, its own share in its place: the same
    // doubles on every run of this decomposition (on 2 ranks those of
    // allToAll's sum of lists: a + b = b + a)
    List<labelList> at(nProcs);     // per sending rank: the cloud index of each row
    forAll(received, proci)
    {
        const List<scalar>& rows = received[proci];
        at[proci].setSize(rows.size()/2);
        forAll(at[proci], k)
        {
            const label i = findSortedIndex(cloud.id, label(rows[2*k]));
            if (i < 0 || !owned_[i])
            {
                FatalErrorInFunction
                    << "rank " << proci << " sent a share of particle "
                    << label(rows[2*k]) << " to rank " << me
                    << ", which does not hold it" << Foam::exit(Foam::FatalError);
            }
            at[proci][k] = i;
        }
    }
    scalarField total(values.size(), 0.0);
    for (label proci = 0; proci < nProcs; ++proci)
    {
        if (proci == me)
        {
            forAll(values, i)
            {
                if (owned_[i]) total[i] += values[i];
            }
            continue;
        }
        forAll(at[proci], k)
        {
            total[at[proci][k]] += received[proci][2*k + 1];
        }
    }
    forAll(values, i)
    {
        if (owned_[i]) values[i] = total[i];
    }

    // The sums back to the ranks that sent shares, in the order they came
    List<List<scalar>> replies(nProcs), sums(nProcs);
    forAll(at, proci)
    {
        replies[proci].setSize(at[proci].size());
        forAll(at[proci], k) replies[proci][k] = values[at[proci][k]];
    }
    Pstream::exchange<List<scalar>, scalar>(replies, sums);
    couplingTraffic::counter().sent += payload(replies) + nProcs*sizeof(label);
    couplingTraffic::counter().received += payload(sums) + nProcs*sizeof(label);
    forAll(sums, proci)
    {
        if (sums[proci].size() != sentFrom[proci].size())
        {
            FatalErrorInFunction
                << "rank " << proci << " answered " << sums[proci].size()
                << " sums for " << sentFrom[proci].size() << " shares"
                << Foam::exit(Foam::FatalError);
        }
        forAll(sums[proci], k) values[sentFrom[proci][k]] = sums[proci][k];
    }
}


void Foam::ekijoka::localExchange::report(Ostream& os) const
{
    const label n = returnReduce(fetched_, sumOp<label>());
    os  << "ekijoka: exchange local: " << n << " particle(s) fetched by tag "
        << "(moved past the halo's margin in a coupling interval)" << endl;
}
