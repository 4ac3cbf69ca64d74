/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::demCoupling

Description
    The coupling core held by the solver: reads constant/demProperties, opens
    LIGGGHTS on the case's deck, keeps the particleCloud, and each coupling
    step sends this rank's loads, advances the DEM and receives the new
    particle state. It follows the scene (sceneProperties.H): with particles
    none it opens no LIGGGHTS and the solver is plain interFoam (pimpleFoam);
    with coupling immersedBoundary it hands the immersedBoundary
    sub-dictionary (or the defaults) to the IB, and refuses one when the
    scene has no coupling.

    The DEM time step comes from the deck. A fixed CFD step must be a whole
    multiple of it; with adjustTimeStep the CFD step is rounded down to a
    whole number of DEM steps. Loads lag by one coupling step (they are
    computed from the state the DEM returned last).

Usage
    constant/demProperties:
    \verbatim
    deck                "DEM/in.liggghts";  // LIGGGHTS deck, relative to the case
    couplingInterval    1;                  // CFD steps per coupling step
    exchange            allToAll;           // optional, the default; or local
    prescribedLoad      { weightFactor 1; } // optional, see prescribedLoad.H
    immersedBoundary    { }                 // optional, see immersedBoundary.H
    \endverbatim

    | key              | meaning                           | type  | required | default  |
    |------------------|-----------------------------------|-------|----------|----------|
    | deck             | LIGGGHTS input deck               | file  | yes      |          |
    | couplingInterval | CFD steps per coupling step       | label | no       | 1        |
    | exchange         | particle exchange: allToAll or    | word  | no       | allToAll |
    |                  | local (localExchange.H)           |       |          |          |
    | prescribedLoad   | fixed loads instead of flow loads | dict  | no       | none     |
    | immersedBoundary | resolved particles in the flow    | dict  | no       | IB off   |
    | guards           | in-run checks (runGuards.H)       | dict  | no       | defaults |

    Before the run (checkStability, demCouplingChecks.C) the CFD and
    particle Courant numbers, the DEM step against the contact of the
    lightest particles, the coupling interval against the contact duration
    and the particle size against the cell size are checked; an unstable
    set-up is refused with the numbers and the fix. After every step the
    particles and the fluid are checked (runGuards); a failure stops the run
    and writes the last good state.

    Restart (demCouplingState.C): at write times the fluid fields, a LIGGGHTS
    restart (<time>/uniform/liggghts.restart, on the master) and the coupling
    state (<time>/uniform/ekijokaCoupling, per rank: the lagged acceleration
    of the virtual mass, the IB load not yet sent, the DEM forces that start
    the next DEM run) are written together. Starting from such a time reads
    them back; the deck sees restart 1 and restartFile (liggghtsDriver.H).

SourceFiles
    demCoupling.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_demCoupling_H
#define ekijoka_demCoupling_H

#include "fvMesh.H"
#include "HashSet.H"
#include "Time.H"
#include "particleCloud.H"
#include "liggghtsDriver.H"
#include "particleExchange.H"
#include "prescribedLoad.H"
#include "particleWriter.H"
#include "stepTimes.H"
#include "immersedBoundary.H"
#include "sceneProperties.H"
#include "runProgress.H"
#include "frameAcceleration.H"
#include "runGuards.H"

namespace Foam
{
namespace ekijoka
{

class demCoupling
{
    //- The coupling state carried between steps, in memory: taken after
    //  every good step (copies, no text), written at write times and when a
    //  guard stops the run (demCouplingState.C)
    struct snapshot
    {
        scalar time = 0;
        label timeIndex = -1;
        long demStep = -1;
        scalar uncoupledTime = 0, couplingTime = 0, maxVelocity = 0;
        labelList ids;
        vectorField acceleration, angularAcceleration;
        vectorField virtualMassForce, virtualMassTorque;
        //- By tag: the forces that start the next DEM run ("pre no") and,
        //  for the last good state, the particles
        std::vector<double> demForce, demTorque;
        std::vector<double> demPosition, demVelocity, demOmega;
        //- exchange local: the tags of those arrays (this rank's atoms)
        std::vector<int> demIds;
        //- This rank's atoms' per-atom fix state (contact histories of
        //  pairs and walls, liggghtsDriver::fixState), for the last good
        //  state's LIGGGHTS restart
        std::vector<double> demFixState;
        immersedBoundary::carriedState ib;
    };

    // Private data

        const fvMesh& mesh_;
        const sceneProperties& scene_;
        const vector g_;
        const fileName dictFile_;
        fileName deckName_;        //!< as given in demProperties
        bool active_;
        label couplingInterval_;
        scalar demTimeStep_;
        scalar uncoupledTime_;     //!< CFD time not yet run by the DEM

        particleCloud cloud_;
        boolList owned_;           //!< centre in this rank's mesh

        autoPtr<liggghtsDriver> dem_;
        autoPtr<particleExchange> exchange_;
        autoPtr<prescribedLoad> load_;
        autoPtr<particleWriter> writer_;
        autoPtr<dictionary> ibDict_;    //!< demProperties, when it has an IB
        immersedBoundary* ib_;
        scalar addedDensity_;      //!< virtual-mass density C_V rho_ref
        labelHashSet weighted_;    //!< tags whose LIGGGHTS density has it
        bool weightedOnce_;        //!< the start's particles have it
        vectorField acceleration_; //!< over the last coupling interval
        vectorField angularAcceleration_;
        vectorField virtualMassForce_;  //!< its term in the last load sent
        vectorField virtualMassTorque_;
        labelList restoredIds_;    //!< the particles of the state read
        frameAcceleration frame_;  //!< a shaken container (fvOptions)
        vectorField frameForce_;   //!< -(m + m_V) a in the last load sent
        scalar couplingTime_;      //!< length of the last coupling interval
        stepTimes times_;
        runProgress progress_;

        fileName restartFile_;     //!< LIGGGHTS restart read (empty: fresh)
        autoPtr<dictionary> restartState_;  //!< coupling state read
        autoPtr<dictionary> guardsDict_;
        autoPtr<runGuards> guards_;
        snapshot lastGood_;        //!< coupling state of the last good step
        particleCloud lastGoodCloud_;
        scalar cellSize_;          //!< IB cell size (0: IB off)


    // Private member functions

        void read(const dictionary& dict);

        //- Find each particle's owner rank; stop if one is outside the mesh
        void locate(const bool atStart);

        //- exchange local: the owners are LIGGGHTS's (no communication)
        void locateLocal(const bool atStart);

        //- exchange local: from every particle on every rank (the checks
        //  before the run) to those near this rank's cells
        void localise();

        //- exchange local: every particle on the master, its loads summed
        //  over the ranks (write times; collective)
        void gatherCloud
        (
            particleCloud& all,
            vectorField& force,
            vectorField& torque
        ) const;

        void printActiveParts() const;

        //- Receive the particles; undo the virtual mass in their density
        //  and estimate their acceleration
        void receive();

        //- exchange local: add to the last receive's (ids, v, omega) the
        //  particles this rank now holds in LIGGGHTS but did not have
        //  then, from the ranks that had them: LIGGGHTS moved them here
        //  from a rank whose cells were elsewhere (its sub-boxes are not
        //  OpenFOAM's), and their lagged acceleration needs the old
        //  velocity (collective: one flag per coupling step)
        void previousFromOtherRanks
        (
            labelList& ids,
            vectorField& velocity,
            vectorField& omega
        ) const;

        //- Give particles new to the run the virtual mass in LIGGGHTS
        //  (collective; the cloud's densities then include it)
        void weighNewParticles();

        //- Values of the particles ids, for the particles to (zero for
        //  one not in ids)
        static vectorField byId
        (
            const labelList& ids,
            const vectorField& values,
            const labelList& to
        );

        //- Virtual mass: LIGGGHTS integrates rho + addedDensity
        void attachVirtualMass(const scalar addedDensity);

        //- Say so when the lightest particle integrates less than twice the
        //  fluid's density with its virtual mass (explicit coupling unstable)
        void warnLightParticles(const scalar referenceDensity) const;

        //- Loads summed over ranks, for output
        void totalLoads(vectorField& force, vectorField& torque) const;

        // Checks (demCouplingChecks.C)

            //- Bad input in the initial particles: overlaps, units
            void checkInitialParticles() const;

            //- The deck reads its particles from a LIGGGHTS restart of its
            //  own (a settled bed), not the solver's restartFile
            bool readsSettledBed() const;

            //- The deck's periodic box against the mesh's cyclic patches,
            //  and a driving mean gradient without them (before receive)
            void checkPeriodic() const;

            //- Refuse an unstable set-up (numbers and fix), before the run
            void checkStability(const Time& runTime) const;

            //- Empty if the particles are fine, else what is wrong and
            //  where the particle was last (collective); with which, the
            //  particle's index there and not where it was (any rank)
            string checkParticles
            (
                const labelList& outside,
                label* which = nullptr
            ) const;

            //- Largest particle speed
            scalar maxParticleSpeed() const;

        // State (demCouplingState.C)

            //- Directory of the LIGGGHTS restart of a time (the master's)
            fileName restartDir(const word& timeName) const;

            //- The LIGGGHTS restart to start from, or empty (fresh start:
            //  at 0, or at a time the fluid wrote alone)
            fileName findRestart() const;

            //- Whether a time was written by a run without particles
            bool fluidAloneAt(const word& timeName) const;

            //- Update s to the coupling state now (collective); the DEM's
            //  arrays are gathered only when the DEM has run since s
            void takeState(snapshot& s) const;

            //- Restore it after the DEM is set up on a restart
            void restoreState();

            //- Set the DEM's per-atom fix state (contact histories) back to
            //  the state's (collective)
            void rewindFixState(const snapshot& state);

            //- Write a state as the time timeName (collective); rewind: set
            //  the DEM back to the state's particles first
            void writeState
            (
                const snapshot& state,
                const word& timeName,
                const bool rewind
            );

            //- Without particles: uniform/ekijokaCoupling with the time
            //  only, written last, so that a run killed at any moment
            //  resumes from its latest whole time like a coupled one
            void writeFluidOnlyState(const Time& runTime) const;

            //- Stop the run: write the last good state, say why, exit 1
            [[noreturn]] void fail(const string& why, const string& fix);

public:

    //- The coupling of this scene (gravity from the scene)
    demCoupling(const fvMesh& mesh, const sceneProperties& scene);


    // Member functions

        bool active() const { return active_; }

        const particleCloud& cloud() const { return cloud_; }

        stepTimes& times() { return times_; }

        //- Gravity in the container's frame now: g - a(t) (a shaken
        //  container: the value its fvOption sets in this step's UEqn)
        vector gravity() const
        {
            return g_ - frame_.value(mesh_.time().value());
        }

        //- The immersedBoundary sub-dictionary, or nullptr (IB off)
        const dictionary* ibDict() const
        {
            return ibDict_.valid() ? &ibDict_->subDict("immersedBoundary") : nullptr;
        }

        const fileName& dictFile() const { return dictFile_; }

        //- The IB whose loads go to the particles at each coupling step;
        //  refuses an IB option the scene's fluid cannot do (solidMixture
        //  without waterAir)
        void attach(immersedBoundary& ib);

        //- Refuse a fixed CFD step that is not a whole number of DEM steps
        void checkDeltaT(const Time& runTime) const;

        //- Round an adjustable CFD step down to whole DEM steps
        void adjustDeltaT(Time& runTime) const;

        //- After ++runTime: couple if this is a coupling step
        void evolve(const Time& runTime);

        //- After the step, before it is written: stop on a broken fluid
        //  (writing the last good state), or keep this step as good
        void checkStep();

        //- At write times: the coupling state (uniform/ekijokaCoupling,
        //  also without particles), particle VTK and CSV
        void write(const Time& runTime);

        //- Print and reset the per-step time split; the progress line
        void endStep();

        void end();
};

} // End namespace ekijoka
} // End namespace Foam

#endif
