#include "liggghtsDriver.H"
#include "library.h"
#include "lammps.h"
#include "modify.h"
#include "atom.h"
#include "fix_gravity.h"
#include <string>
#include <vector>

Foam::ekijoka::liggghtsDriver::liggghtsDriver
(
    const fileName& deck,
    const fileName& logFile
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
    std::vector<char*> argv;
    for (auto& a : args)
    {
        argv.push_back(&a[0]);
    }
    lammps_open(int(argv.size()), argv.data(), comm_, &lmp_);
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
