/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::liggghtsDriver

Description
    LIGGGHTS opened in this process through its library interface (library.h)
    on a duplicate of the solver's communicator, so that its messages never
    mix with OpenFOAM's. Reads the user's deck, then advances the DEM with
    "run N pre no post no" (the first run does the full set-up).

    In a serial OpenFOAM run MPI is not initialised by OpenFOAM; LIGGGHTS
    needs it, so the driver initialises (and finalises) it itself.

    Restart: the deck is read with two index variables set first, restart
    (0 or 1) and restartFile (the LIGGGHTS restart to read), so that a deck
    can skip its creation commands and read_restart instead (README, "Restart").

SourceFiles
    liggghtsDriver.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_liggghtsDriver_H
#define ekijoka_liggghtsDriver_H

#include "fileName.H"
#include "vector.H"
#include "FixedList.H"
#include <mpi.h>
#include <string>
#include <vector>

namespace Foam
{
namespace ekijoka
{

class liggghtsDriver
{
    // Private data

        void* lmp_;
        MPI_Comm comm_;
        bool ownsMpi_;
        bool setUp_;
        fileName deck_;

public:

    //- Open LIGGGHTS and read the deck (already checked to be readable);
    //  a non-empty restartFile sets the deck's restart variables
    //  and preamble (commands, e.g. processors) is run before the deck
    liggghtsDriver
    (
        const fileName& deck,
        const fileName& logFile,
        const fileName& restartFile = fileName::null,
        const std::string& preamble = std::string()
    );

    liggghtsDriver(const liggghtsDriver&) = delete;
    void operator=(const liggghtsDriver&) = delete;

    ~liggghtsDriver();


    // Member functions

        //- The LIGGGHTS instance, for the exchange
        void* handle() const { return lmp_; }

        const fileName& deck() const { return deck_; }

        //- The DEM time step set by the deck (timestep command)
        double timeStep() const;

        //- Number of particles
        long nParticles() const;

        //- The largest particle tag (tags of deleted particles leave gaps)
        long maxTag() const;

        //- The sum of the deck's fix gravity accelerations (after the
        //  set-up run), zero without one
        vector gravity() const;

        //- The simulation box (after the set-up run) and whether each of
        //  its directions is periodic (the deck's boundary p)
        void box(vector& lo, vector& hi, FixedList<bool, 3>& periodic) const;

        //- Whether the deck defines fix couple/cfd and couple/cfd/force
        bool hasCouplingFix() const;

        //- Whether the deck has "atom_modify map array" (or hash)
        bool hasAtomMap() const;

        //- The DEM step counter (update->ntimestep)
        long step() const;

        //- Normal contact stiffness and damping of the hooke/stiffness
        //  model, queried from its fix property/global entries (the largest
        //  over type pairs). False if the deck has no kn (another model).
        //  perMass: the damping is gamman (times m_eff), not gamman_abs.
        bool normalContact(double& kn, double& gamman, bool& perMass) const;

        //- A per-atom array ("x", "v", "omega", "f", "torque"), 3 per tag
        //  from 1 to maxTag (zero for a deleted tag; collective)
        std::vector<double> gather(const char* name) const;

        //- Set a per-atom array of all atoms, 3 per tag from 1 (tags
        //  beyond the array are left as they are)
        void scatter(const char* name, std::vector<double> values);

        //- The tags of the atoms this rank holds (its nlocal atoms)
        std::vector<int> localTags() const;

        //- A per-atom array ("x", "v", "omega", "f", "torque") of this
        //  rank's atoms, 3 per atom in the order of localTags (no
        //  communication)
        std::vector<double> local(const char* name) const;

        //- Set a per-atom array of this rank's atoms from values given by
        //  tag (3 per tag); tags this rank does not hold are skipped
        void setLocal
        (
            const char* name,
            const std::vector<int>& tags,
            const std::vector<double>& values
        );

        //- The per-atom state of the fixes whose per-atom state a restart
        //  keeps (restart_peratom: the contact history of the pairs and of
        //  the walls, the coupling's per-atom properties), for this rank's
        //  atoms (no communication): the pair history is first copied from
        //  the neighbour list to the atoms, as write_restart does (which
        //  changes no result: the next reneighbouring copies it again)
        std::vector<double> fixState() const;

        //- Set a fixState (of any rank) back in the atoms this rank holds;
        //  the next writeRestart writes it. The atoms not in it keep
        //  theirs. False (nothing set) if the deck's fixes have changed.
        bool setFixState(std::vector<double> state);

        //- write_restart, keeping each atom's force and torque: it moves
        //  atoms to the rank whose sub-box holds them, and a moved atom
        //  would start the next run ("pre no") without its forces
        //  (collective)
        void writeRestart(const fileName& file);

        //- This rank's sub-box of the LIGGGHTS box (after the set-up)
        void subDomain(vector& lo, vector& hi) const;

        //- The set-up run ("run 0") after which runs continue with "pre no":
        //  on a restart, so that the forces restored after it start the next
        //  run as they would have in the unstopped run
        void setUp();


        //- Make every fix rigid weigh its bodies again at the next set-up
        //  run: it weighs them (mass, centre, inertia) once, at the first,
        //  and the virtual mass changes the densities after that. False if
        //  the deck has no fix rigid.
        bool reweighRigidBodies();

        //- The fix rigid body of each tag from 1 to maxTag, numbered from 1
        //  over all fix rigid (0: none; collective)
        std::vector<int> rigidBodies() const;

        //- fix couple/cfd/force's per-atom load array ("dragforce" or
        //  "hdtorque"), one row per local atom (a clear error without it)
        double** loadArray(const char* name) const;

        //- The loads fix couple/cfd/force added at the last DEM step (its
        //  arrays, 6 per local atom: force, torque), to be called before
        //  the exchange sends new ones
        std::vector<double> appliedLoads() const;

        //- After the exchange has sent new loads: in the forces and torques
        //  the next run starts from (those of the last DEM step), the new
        //  loads replace those of appliedLoads, so that the run's first
        //  half-step uses them too. A component that is exactly zero is
        //  left as it is (held by a fix: freeze, setforce, enforce2d).
        //  Nothing before the first run, whose set-up adds the loads sent.
        void startWithSentLoads(const std::vector<double>& applied);

        //- Run one LIGGGHTS command
        void command(const std::string& line);

        //- Advance the DEM by n steps (n = 0 only sets up)
        void run(const long n);
};

} // End namespace ekijoka
} // End namespace Foam

#endif
