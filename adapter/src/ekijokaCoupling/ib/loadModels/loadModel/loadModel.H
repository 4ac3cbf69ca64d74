/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::loadModel

Description
    The hydrodynamic load (force and torque) of the fluid on each resolved
    particle, run-time selectable: momentumExchange (the default) or
    surfaceTraction. A model gives the load of one CFD step (stepLoad);
    this base class averages it over the CFD steps of a coupling interval
    and adds the mean to the cloud's loads (addLoads). Each rank sums over
    its own cells only; the exchange adds the shares of all ranks.

    The load is sent one coupling step late: the first DEM step of a new
    particle would see gravity alone (a neutral particle sank at 0.4 g for
    that step and kept the speed), so the first load of a new particle is
    the buoyancy of the fluid at rest, -sum(phiS rho g V).

    2D meshes (particleStencils.H): the flow acts on a disk of the mesh's
    thickness t, LIGGGHTS moves a sphere of the same radius and density.
    The load sent is scaled by the mass ratio m_sphere/m_disk = 4R/(3t)
    (torque: by the inertia ratio, 0.8 of that), so that the sphere
    accelerates as the disk would; a neutrally buoyant disk stays neutrally
    buoyant. Contacts are those of the spheres. With fluidRadiusRatio c the
    disk has radius c R: the ratio is 4R/(3 c^2 t) (torque: 0.8/c^2 of that).

    Virtual-mass stabilisation (Schwarz, Kempe & Froehlich 2015): the load
    is explicit (computed in one step, applied in the next), so the part of
    it that answers the particle's own acceleration (the fluid the forcing
    drags along: added mass, and at coarse resolution the forcing band) acts
    one step late; it grows when that mass exceeds the particle's. With C_V,
    LIGGGHTS integrates the mass m + C_V rho_ref V and we send
    F + C_V rho_ref V (a_lag - g) (demCoupling), which is the same equation
    of motion up to the lag of the added term; stable while
    m_a < m + 2 C_V rho_ref V. The contact inertia is that of the heavier
    mass: collisions last longer.

Usage
    In the immersedBoundary sub-dictionary of constant/demProperties:
    \verbatim
    immersedBoundary
    {
        force            momentumExchange;  // or surfaceTraction
        virtualMass      1.5;   // C_V (optional; 0 = off)
        referenceDensity 1000;  // rho_f for C_V (required with virtualMass)
    }
    \endverbatim

    | key              | meaning                          | type   | required         | default          |
    |------------------|----------------------------------|--------|------------------|------------------|
    | force            | the load model                   | word   | no               | momentumExchange |
    | virtualMass      | C_V of the virtual-mass          | scalar | no               | 0                |
    |                  | stabilisation                    |        |                  |                  |
    | referenceDensity | fluid density for C_V [kg/m^3]   | scalar | with virtualMass |                  |

SourceFiles
    loadModel.C
    loadModelNew.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_loadModel_H
#define ekijoka_loadModel_H

#include "particleStencils.H"
#include "solidFraction.H"
#include "directForcing.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include <functional>

namespace Foam
{
namespace ekijoka
{

//- What the IB carries from one step to the next that is not in a field:
//  the particles it belongs to, the load not yet sent and the inner
//  momentum of the last step (momentumExchange)
struct carriedLoadState
{
    labelList ids;
    vectorField impulse, angularImpulse;
    scalar impulseTime = 0;
    vectorField momentum, angularMomentum;

    //- As the sub-dictionary immersedBoundary (readState reads it)
    void write(Ostream& os) const;
};


class loadModel
{
    // Private data

        scalar virtualMass_;            //!< C_V of the stabilisation
        scalar referenceDensity_;       //!< rho_f of the stabilisation

        // Per particle (this rank's share): the load since the last addLoads
        vectorField impulse_, angImpulse_;
        scalar impulseTime_;
        vectorField startForce_;        //!< load before the first step


    // Private member functions

        //- Add a load on the disks/spheres of the fluid to the cloud's
        void addScaled
        (
            particleCloud& cloud,
            const vectorField& F,
            const vectorField& T
        ) const;

protected:

    // Protected data

        const particleStencils& stencils_;
        const solidFraction& solid_;
        const directForcing& forcing_;

        //- Sums a per-particle share over the ranks (setShareSum)
        std::function<void(scalarField&)> sumShares_;


    // Protected member functions

        //- Another set of particles: the model's own state, kept by index
        //  from (-1: not in the last set; new to the run if fresh, else it
        //  had no cells here), after the fluid inside the fresh ones has
        //  taken their velocity
        virtual void startModel
        (
            const volScalarField& rho,
            const volVectorField& U,
            const labelList& from,
            const boolList& fresh
        )
        {}

        //- A per-particle field taken over to the new set: from[i] < 0
        //  starts at zero
        static vectorField remap(const vectorField& old, const labelList& from);

        //- Add this CFD step's load on each particle to F and T
        virtual void stepLoad
        (
            const volScalarField& rho,
            const volVectorField& U,
            const volScalarField& p,
            const volScalarField& mu,
            const vector& g,
            vectorField& F,
            vectorField& T
        ) = 0;

public:

    //- Runtime type information
    TypeName("loadModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        loadModel,
        dictionary,
        (
            const dictionary& dict,
            const fileName& dictFile,
            const particleStencils& stencils,
            const solidFraction& solid,
            const directForcing& forcing
        ),
        (dict, dictFile, stencils, solid, forcing)
    );


    // Constructors

        //- Read the virtual mass from dict
        loadModel
        (
            const dictionary& dict,
            const fileName& dictFile,
            const particleStencils& stencils,
            const solidFraction& solid,
            const directForcing& forcing
        );

        //- No copy construct
        loadModel(const loadModel&) = delete;


    //- The model named by the key force of dict (default momentumExchange)
    static autoPtr<loadModel> New
    (
        const dictionary& dict,
        const fileName& dictFile,
        const particleStencils& stencils,
        const solidFraction& solid,
        const directForcing& forcing
    );


    virtual ~loadModel() = default;


    // Member functions

        //- C_V and rho_ref of the virtual-mass stabilisation
        scalar virtualMass() const { return virtualMass_; }
        scalar referenceDensity() const { return referenceDensity_; }

        //- How a per-particle share (index in the cloud) is summed over
        //  the ranks: the coupling gives its exchange's, which knows where
        //  the particles are. Until then the lists are summed (right when
        //  the cloud is the same on every rank)
        void setShareSum(std::function<void(scalarField&)> sum)
        {
            sumShares_ = std::move(sum);
        }

        //- Whether the load reads the pressure and the viscosity given to
        //  computeLoads: a solver builds them only then (a field over the
        //  whole mesh each step, for a load that needs a few cells)
        virtual bool needsStress() const { return false; }

        //- Another (or the first) set of particles: the load since the last
        //  addLoads is kept per particle (index in the last set: from, -1
        //  for none), and the first load is the buoyancy of the fluid at rest
        void start
        (
            const volScalarField& rho,
            const volVectorField& U,
            const vector& g,
            const labelList& from,
            const boolList& fresh
        );

        //- After the PIMPLE loop: this step's load on each particle
        void computeLoads
        (
            const volScalarField& rho,
            const volVectorField& U,
            const volScalarField& p,
            const volScalarField& mu,
            const vector& g
        );

        //- Add the mean load since the last call to the cloud's loads
        void addLoads(particleCloud& cloud);

        //- The load not yet sent (and the model's state) into s
        virtual void saveState(carriedLoadState& s) const;

        //- Restore it from the sub-dictionary immersedBoundary
        virtual void readState(const dictionary& dict);
};

} // End namespace ekijoka
} // End namespace Foam

#endif
