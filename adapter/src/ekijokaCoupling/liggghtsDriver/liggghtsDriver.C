#include "liggghtsDriver.H"
#include "library.h"
#include "library_cfd_coupling.h"
#include "lammps.h"
#include "modify.h"
#include "atom.h"
#include "fix.h"
#include "fix_gravity.h"
#include "fix_rigid.h"
#include "comm.h"
#include "force.h"
#include "pair.h"
#include "update.h"
#include "domain.h"
#include "fix_property_global.h"
#include "domain.h"
#include "error.H"
#include "Pstream.H"
#include "scalarList.H"
#include "labelList.H"
#include <algorithm>
#include <string>
#include <vector>

Foam::ekijoka::liggghtsDriver::liggghtsDriver
(
    const fileName& deck,
    const fileName& logFile,
    const fileName& restartFile,
    const std::string& preamble
)
:
    lmp_(nullptr),
    comm_(MPI_COMM_NULL),
    ownsMpi_(false),
    setUp_(false),
    deck_(deck)
{
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised)
    {
        MPI_Init(nullptr, nullptr);
        ownsMpi_ = true;
    }
    MPI_Comm_dup(MPI_COMM_WORLD, &comm_);

    std::vector<std::string> args{"liggghts", "-log", logFile};
    // index variables: a deck's own "variable restart index 0" is then ignored
    args.insert
    (
        args.end(),
        {"-var", "restart", restartFile.empty() ? "0" : "1",
         "-var", "restartFile", restartFile.empty() ? "none" : restartFile}
    );
    std::vector<char*> argv;
    for (auto& a : args)
    {
        argv.push_back(&a[0]);
    }
    lammps_open(int(argv.size()), argv.data(), comm_, &lmp_);
    if (!preamble.empty())
    {
        command(preamble);
    }
    lammps_file(lmp_, const_cast<char*>(deck_.c_str()));
}


Foam::ekijoka::liggghtsDriver::~liggghtsDriver()
{
    if (lmp_)
    {
        lammps_close(lmp_);
    }
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (!finalised)
    {
        MPI_Comm_free(&comm_);
        if (ownsMpi_)
        {
            MPI_Finalize();
        }
    }
}


double Foam::ekijoka::liggghtsDriver::timeStep() const
{
    return *static_cast<double*>
    (
        lammps_extract_global(lmp_, const_cast<char*>("dt"))
    );
}


long Foam::ekijoka::liggghtsDriver::nParticles() const
{
    return lammps_get_natoms(lmp_);
}


void Foam::ekijoka::liggghtsDriver::box
(
    vector& lo,
    vector& hi,
    FixedList<bool, 3>& periodic
) const
{
    auto* lmp = static_cast<LAMMPS_NS::LAMMPS*>(lmp_);
    const LAMMPS_NS::Domain& dom = *lmp->domain;
    lo = vector(dom.boxlo[0], dom.boxlo[1], dom.boxlo[2]);
    hi = vector(dom.boxhi[0], dom.boxhi[1], dom.boxhi[2]);
    periodic = {bool(dom.xperiodic), bool(dom.yperiodic), bool(dom.zperiodic)};
}


Foam::vector Foam::ekijoka::liggghtsDriver::gravity() const
{
    auto* lmp = static_cast<LAMMPS_NS::LAMMPS*>(lmp_);
    vector g(Zero);
    for (int i = 0; i < lmp->modify->nfix; ++i)
    {
        auto* fix = dynamic_cast<LAMMPS_NS::FixGravity*>(lmp->modify->fix[i]);
        if (fix)
        {
            double gi[3];
            fix->get_gravity(gi);
            g += vector(gi[0], gi[1], gi[2]);
        }
    }
    return g;
}


bool Foam::ekijoka::liggghtsDriver::hasAtomMap() const
{
    // fix couple/cfd finds particles by tag: needs "atom_modify map array"
    return static_cast<LAMMPS_NS::LAMMPS*>(lmp_)->atom->map_style != 0;
}


bool Foam::ekijoka::liggghtsDriver::hasCouplingFix() const
{
    // library_cfd_coupling's locate_coupling_fix() aborts when there is none;
    // ask the fix list instead, so that we can say what to add.
    auto* lmp = static_cast<LAMMPS_NS::LAMMPS*>(lmp_);
    return lmp->modify->find_fix_style_strict("couple/cfd", 0) != nullptr
        && lmp->modify->find_fix_style_strict("couple/cfd/force", 0) != nullptr;
}


void Foam::ekijoka::liggghtsDriver::command(const std::string& line)
{
    lammps_command(lmp_, const_cast<char*>(line.c_str()));
}


void Foam::ekijoka::liggghtsDriver::run(const long n)
{
    // The first run sets up neighbour lists and the coupling fix; later runs
    // continue from there without repeating it. The forces that start a run
    // are those computed at the end of the previous one, so a changed load
    // acts from the second half-step of the coupling interval on (as in
    // CFDEMcoupling); a constant load acts exactly.
    // A set-up run (n = 0) does not count: the first real run must compute
    // its initial forces with the loads just sent, or its first half-step
    // would use none.
    const std::string opts = setUp_ ? " pre no post no" : "";
    command("run " + std::to_string(n) + opts);
    setUp_ = setUp_ || n > 0;
}


double** Foam::ekijoka::liggghtsDriver::loadArray(const char* name) const
{
    LAMMPS_NS::Fix* fix = static_cast<LAMMPS_NS::LAMMPS*>(lmp_)->modify->find_fix_property
    (
        name, "property/atom", "vector", 0, 0, "ekijoka liggghtsDriver", false
    );
    if (!fix)
    {
        FatalErrorInFunction
            << "LIGGGHTS has no per-atom " << name << " (fix couple/cfd/force "
            << "defines it): add fix couple/cfd/force to the deck"
            << Foam::exit(Foam::FatalError);
    }
    return fix->array_atom;
}


std::vector<double> Foam::ekijoka::liggghtsDriver::appliedLoads() const
{
    // before the first run there is nothing to replace (startWithSentLoads)
    if (!setUp_) return {};
    const int n = static_cast<LAMMPS_NS::LAMMPS*>(lmp_)->atom->nlocal;
    double** F = loadArray("dragforce");
    double** T = loadArray("hdtorque");
    std::vector<double> loads(6*size_t(n));
    for (int i = 0; i < n; ++i)
    {
        for (int d = 0; d < 3; ++d)
        {
            loads[6*i + d] = F[i][d];
            loads[6*i + 3 + d] = T[i][d];
        }
    }
    return loads;
}


void Foam::ekijoka::liggghtsDriver::startWithSentLoads
(
    const std::vector<double>& applied
)
{
    // A run without set-up ("pre no") starts from the forces of the last
    // DEM step, the old loads in them: its first half-step (velocity
    // Verlet's v += dt/2 f/m) would take the old load, the new one acting
    // from the second half-step on. With one DEM step per coupling step the
    // particles then felt the mean of the last two loads, a lag that made
    // a packed bed in a viscous pore fluid unstable (the liquefaction bed
    // at nu 5e-4 with one DEM step per step: an IB slip of 1 m/s within
    // 300 steps; stable with two; docs/validation.md).
    if (!setUp_) return;
    LAMMPS_NS::Atom* atom = static_cast<LAMMPS_NS::LAMMPS*>(lmp_)->atom;
    double** F = loadArray("dragforce");
    double** T = loadArray("hdtorque");
    const int n = std::min(atom->nlocal, int(applied.size()/6));
    for (int i = 0; i < n; ++i)
    {
        for (int d = 0; d < 3; ++d)
        {
            if (atom->f[i][d] != 0)
            {
                atom->f[i][d] += F[i][d] - applied[6*i + d];
            }
            if (atom->torque && atom->torque[i][d] != 0)
            {
                atom->torque[i][d] += T[i][d] - applied[6*i + 3 + d];
            }
        }
    }
}


long Foam::ekijoka::liggghtsDriver::step() const
{
    return static_cast<LAMMPS_NS::LAMMPS*>(lmp_)->update->ntimestep;
}


bool Foam::ekijoka::liggghtsDriver::normalContact
(
    double& kn,
    double& gamman,
    bool& perMass
) const
{
    auto* lmp = static_cast<LAMMPS_NS::LAMMPS*>(lmp_);
    const int n = lmp->atom->ntypes;
    // the same look-up the contact model makes (errflag false: absent is fine)
    auto find = [&](const char* name)
    {
        return static_cast<LAMMPS_NS::FixPropertyGlobal*>
        (
            lmp->modify->find_fix_property
            (
                name, "property/global", "peratomtypepair", n, n, "ekijoka", false
            )
        );
    };
    auto* k = find("kn");
    if (!k) return false;
    auto* gAbs = find("gamman_abs");
    auto* gRel = find("gamman");
    // Both given: the model reads one of them; take no damping, which gives
    // the shortest (conservative) contact duration
    perMass = (gRel && !gAbs);
    auto* g = (gAbs && gRel) ? nullptr : (gAbs ? gAbs : gRel);
    kn = 0;
    gamman = 0;
    for (int i = 0; i < n; ++i)
    {
        for (int j = 0; j < n; ++j)
        {
            if (k->compute_array(i, j) > kn)
            {
                kn = k->compute_array(i, j);
                gamman = g ? g->compute_array(i, j) : 0;
            }
        }
    }
    return true;
}


long Foam::ekijoka::liggghtsDriver::maxTag() const
{
    return liggghts_get_maxtag(lmp_);
}


std::vector<double> Foam::ekijoka::liggghtsDriver::gather(const char* name) const
{
    // By tag, over the local atoms of every rank: lammps_gather_atoms refuses
    // tags with gaps (particles deleted mid-run), where a deleted tag's row
    // stays zero here
    auto* lmp = static_cast<LAMMPS_NS::LAMMPS*>(lmp_);
    const LAMMPS_NS::Atom& atom = *lmp->atom;
    const auto* a = static_cast<double**>(lmp->atom->extract(name));
    const long n = maxTag();
    std::vector<double> local(3*n, 0.0), values(3*n, 0.0);
    for (int i = 0; a && i < atom.nlocal; ++i)
    {
        const long row = 3*(long(atom.tag[i]) - 1);
        for (int k = 0; k < 3; ++k) local[row + k] = a[i][k];
    }
    MPI_Allreduce
    (
        local.data(), values.data(), int(3*n), MPI_DOUBLE, MPI_SUM, comm_
    );
    return values;
}


void Foam::ekijoka::liggghtsDriver::scatter
(
    const char* name,
    std::vector<double> values
)
{
    auto* lmp = static_cast<LAMMPS_NS::LAMMPS*>(lmp_);
    const LAMMPS_NS::Atom& atom = *lmp->atom;
    auto* a = static_cast<double**>(lmp->atom->extract(name));
    for (int i = 0; a && i < atom.nlocal; ++i)
    {
        const size_t row = 3*(size_t(atom.tag[i]) - 1);
        if (row + 3 > values.size()) continue;   // inserted since the gather
        for (int k = 0; k < 3; ++k) a[i][k] = values[row + k];
    }
}


namespace
{

// FixRigid's one-time set-up flag is protected: reach it through a derived
// class's pointer to member (the flag itself, not a copy of the fix)
struct rigidFlag
:
    LAMMPS_NS::FixRigid
{
    static int& first(LAMMPS_NS::FixRigid& fix)
    {
        return fix.*(&rigidFlag::firstflag);
    }

    //- Each local atom's body (-1: none) and the number of bodies
    static const int* bodyOf(const LAMMPS_NS::FixRigid& fix)
    {
        return fix.*(&rigidFlag::body);
    }

    static int bodies(const LAMMPS_NS::FixRigid& fix)
    {
        return fix.*(&rigidFlag::nbody);
    }
};

} // End anonymous namespace


bool Foam::ekijoka::liggghtsDriver::reweighRigidBodies()
{
    auto* lmp = static_cast<LAMMPS_NS::LAMMPS*>(lmp_);
    bool found = false;
    for (int i = 0; i < lmp->modify->nfix; ++i)
    {
        LAMMPS_NS::Fix* fix = lmp->modify->fix[i];
        if (std::string(fix->style) != "rigid") continue;
        // init() of the next run with set-up (pre yes) then sums the
        // masses, centres and inertia of the bodies' atoms as they are now
        rigidFlag::first(*static_cast<LAMMPS_NS::FixRigid*>(fix)) = 1;
        found = true;
    }
    return found;
}


std::vector<int> Foam::ekijoka::liggghtsDriver::rigidBodies() const
{
    auto* lmp = static_cast<LAMMPS_NS::LAMMPS*>(lmp_);
    const LAMMPS_NS::Atom& atom = *lmp->atom;
    const long n = maxTag();
    std::vector<int> local(n, 0), bodies(n, 0);
    int offset = 0;
    for (int f = 0; f < lmp->modify->nfix; ++f)
    {
        LAMMPS_NS::Fix* fix = lmp->modify->fix[f];
        if (std::string(fix->style) != "rigid") continue;
        const auto& rigid = *static_cast<LAMMPS_NS::FixRigid*>(fix);
        const int* body = rigidFlag::bodyOf(rigid);
        for (int i = 0; body && i < atom.nlocal; ++i)
        {
            if (body[i] >= 0) local[atom.tag[i] - 1] = offset + body[i] + 1;
        }
        offset += rigidFlag::bodies(rigid);
    }
    MPI_Allreduce
    (
        local.data(), bodies.data(), int(n), MPI_INT, MPI_MAX,
        comm_
    );
    return bodies;
}


void Foam::ekijoka::liggghtsDriver::setUp()
{
    command("run 0");
    setUp_ = true;
}


namespace
{

double** perAtomVector(LAMMPS_NS::Atom* atom, const char* name)
{
    const std::string n(name);
    if (n == "x") return atom->x;
    if (n == "v") return atom->v;
    if (n == "omega") return atom->omega;
    if (n == "f") return atom->f;
    if (n == "torque") return atom->torque;
    FatalErrorInFunction
        << "no per-atom vector " << name << Foam::exit(Foam::FatalError);
    return nullptr;
}

} // End anonymous namespace


namespace
{

// The fixes whose per-atom state write_restart stores, in the fix list's
// order
std::vector<LAMMPS_NS::Fix*> restartFixes(LAMMPS_NS::LAMMPS* lmp)
{
    std::vector<LAMMPS_NS::Fix*> fixes;
    for (int i = 0; i < lmp->modify->nfix; ++i)
    {
        if (lmp->modify->fix[i]->restart_peratom)
        {
            fixes.push_back(lmp->modify->fix[i]);
        }
    }
    return fixes;
}


// During a run the pair contact history lives in the neighbour list; its
// fix holds the per-atom copy that a restart writes and an exchange packs.
// Bring that copy up to date as write_restart does (setup_pre_exchange:
// only if the pair has computed since the last copy)
void historyToAtoms
(
    LAMMPS_NS::LAMMPS* lmp,
    const std::vector<LAMMPS_NS::Fix*>& fixes
)
{
    // before the first set-up there is no neighbour list (and the fix's
    // arrays hold all there is)
    const LAMMPS_NS::Pair* pair = lmp->force->pair;
    if (!pair || !pair->list) return;
    for (LAMMPS_NS::Fix* f : fixes)
    {
        if (std::string(f->style) == "contacthistory") f->setup_pre_exchange();
    }
}

} // End anonymous namespace


std::vector<double> Foam::ekijoka::liggghtsDriver::fixState() const
{
    auto* lmp = static_cast<LAMMPS_NS::LAMMPS*>(lmp_);
    const std::vector<LAMMPS_NS::Fix*> fixes = restartFixes(lmp);
    historyToAtoms(lmp, fixes);
    const LAMMPS_NS::Atom& atom = *lmp->atom;
    // the number of fixes, then per atom: tag, and per fix the count and
    // the values of its pack_exchange (the state an atom carries to
    // another rank)
    std::vector<double> state{double(fixes.size())};
    state.reserve(atom.nlocal*(1 + 8*fixes.size()));
    std::vector<double> buf;
    for (int i = 0; i < atom.nlocal; ++i)
    {
        state.push_back(atom.tag[i]);
        for (LAMMPS_NS::Fix* f : fixes)
        {
            // size_restart bounds it (the restart's record is the same
            // values plus a count); the exchange's bound, for any other fix
            const size_t bound = size_t
            (
                std::max(f->size_restart(i), lmp->comm->maxexchange_fix)
            ) + 16;
            if (buf.size() < bound) buf.resize(bound);
            const int n = f->pack_exchange(i, buf.data());
            state.push_back(n);
            state.insert(state.end(), buf.begin(), buf.begin() + n);
        }
    }
    return state;
}


bool Foam::ekijoka::liggghtsDriver::setFixState(std::vector<double> state)
{
    auto* lmp = static_cast<LAMMPS_NS::LAMMPS*>(lmp_);
    const std::vector<LAMMPS_NS::Fix*> fixes = restartFixes(lmp);
    if (state.empty() || size_t(state[0]) != fixes.size()) return false;
    // the atoms not in the state (inserted since) keep their own history,
    // and write_restart then takes the arrays as set here
    historyToAtoms(lmp, fixes);
    LAMMPS_NS::Atom& atom = *lmp->atom;
    for (size_t k = 1; k < state.size();)
    {
        const int m = atom.map(int(state[k++]));
        const bool mine = (m >= 0 && m < atom.nlocal);
        for (LAMMPS_NS::Fix* f : fixes)
        {
            const size_t n = size_t(state[k++]);
            if (mine) f->unpack_exchange(m, &state[k]);
            k += n;
        }
    }
    return true;
}


std::vector<int> Foam::ekijoka::liggghtsDriver::localTags() const
{
    const auto* atom = static_cast<LAMMPS_NS::LAMMPS*>(lmp_)->atom;
    return std::vector<int>(atom->tag, atom->tag + atom->nlocal);
}


std::vector<double> Foam::ekijoka::liggghtsDriver::local(const char* name) const
{
    auto* atom = static_cast<LAMMPS_NS::LAMMPS*>(lmp_)->atom;
    double** a = perAtomVector(atom, name);
    std::vector<double> values(3*atom->nlocal);
    for (int i = 0; i < atom->nlocal; ++i)
    {
        for (int d = 0; d < 3; ++d) values[3*i + d] = a[i][d];
    }
    return values;
}


void Foam::ekijoka::liggghtsDriver::setLocal
(
    const char* name,
    const std::vector<int>& tags,
    const std::vector<double>& values
)
{
    auto* atom = static_cast<LAMMPS_NS::LAMMPS*>(lmp_)->atom;
    double** a = perAtomVector(atom, name);
    for (size_t k = 0; k < tags.size(); ++k)
    {
        const int m = atom->map(tags[k]);
        if (m < 0 || m >= atom->nlocal) continue;
        for (int d = 0; d < 3; ++d) a[m][d] = values[3*k + d];
    }
}


void Foam::ekijoka::liggghtsDriver::subDomain(vector& lo, vector& hi) const
{
    const auto* domain = static_cast<LAMMPS_NS::LAMMPS*>(lmp_)->domain;
    lo = vector(domain->sublo[0], domain->sublo[1], domain->sublo[2]);
    hi = vector(domain->subhi[0], domain->subhi[1], domain->subhi[2]);
}


void Foam::ekijoka::liggghtsDriver::writeRestart(const fileName& file)
{
    // write_restart moves atoms to the rank that owns their position and
    // rebuilds the ghosts (wrapping periodic ones), but keeps the neighbour
    // lists of the old order, and a moved atom leaves its force behind: the
    // next run without set-up (pre no) then integrated a particle that had
    // crossed to another rank with a wrong force (on 2 ranks a free sphere
    // differed from 1 rank by 2 % of its speed when every step was written)
    // and could pair the wrong atoms. Set up again (neighbour lists, ghosts;
    // the set-up does not advance the contact history) and put the forces
    // of the run's last step back, so the next run starts as it would have.
    const std::vector<int> tags = localTags();
    const std::vector<double> f = local("f"), torque = local("torque");
    command("write_restart " + file);
    command("run 0 post no");

    // the atoms still here get theirs back (at their new index)
    setLocal("f", tags, f);
    setLocal("torque", tags, torque);
    if (!Pstream::parRun()) return;

    // those that moved: to every rank, which sets the ones it holds now
    auto* atom = static_cast<LAMMPS_NS::LAMMPS*>(lmp_)->atom;
    DynamicList<label> moved;
    DynamicList<scalar> movedValues;
    for (size_t k = 0; k < tags.size(); ++k)
    {
        const int m = atom->map(tags[k]);
        if (m >= 0 && m < atom->nlocal) continue;
        moved.append(tags[k]);
        for (int d = 0; d < 3; ++d) movedValues.append(f[3*k + d]);
        for (int d = 0; d < 3; ++d) movedValues.append(torque[3*k + d]);
    }
    const label nMoved = returnReduce(moved.size(), sumOp<label>());
    if (nMoved == 0) return;
    List<labelList> allTags(Pstream::nProcs());
    List<scalarList> allValues(Pstream::nProcs());
    allTags[Pstream::myProcNo()] = moved;
    allValues[Pstream::myProcNo()] = movedValues;
    Pstream::gatherList(allTags);
    Pstream::scatterList(allTags);
    Pstream::gatherList(allValues);
    Pstream::scatterList(allValues);
    forAll(allTags, proci)
    {
        forAll(allTags[proci], k)
        {
            const int m = atom->map(allTags[proci][k]);
            if (m < 0 || m >= atom->nlocal) continue;
            for (int d = 0; d < 3; ++d)
            {
                atom->f[m][d] = allValues[proci][6*k + d];
                atom->torque[m][d] = allValues[proci][6*k + 3 + d];
            }
        }
    }
}
