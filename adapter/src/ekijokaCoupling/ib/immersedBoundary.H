/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::immersedBoundary

Description
    Direct-forcing immersed boundary for the resolved particles: what the
    solvers call. It reads the immersedBoundary sub-dictionary and holds
    the parts, each with its own manual:

      - particleStencils: which cells are near which particle, the forcing
        cells and their probes, kept from step to step (uses cellLocator);
        the cell size and the 2D geometry;
      - solidFraction: the solid density function phiS, and the mixture of
        solidMixture (mixSolidDensity, mixSolidViscosity);
      - directForcing: the target velocities and the forcing term
        (addForcing, correct);
      - loadModels: the load on each particle, run-time selected by force
        (momentumExchange, surfaceTraction), averaged over a coupling
        interval and sent one coupling step late (computeLoads, addLoads).

    A CFD step: update (the particles moved: find their cells, phiS and the
    forcing cells), in each pressure corrector addForcing and correct,
    after the PIMPLE loop computeLoads; at the coupling step the coupling
    calls addLoads.

Usage
    In constant/demProperties (all keys optional; coupling immersedBoundary
    without the sub-dictionary takes the defaults):
    \verbatim
    immersedBoundary
    {
        force            momentumExchange;  // or surfaceTraction
        forcingBand      0.25;  // forcing cells reach d < band (cells)
        probeDistance    1;     // l, from the surface (cells)
        fluidRadiusRatio 1;     // 2D only: the disk's radius / R
        solidWidth       1;     // w of phiS on each side (cells)
        solidMixture     off;   // on: phiS enters rho and mu (the seed)
        solidViscosity   1e-3;  // mu_s [Pa s] (default: the fluid's)
        virtualMass      1.5;   // C_V (optional; 0 = off)
        referenceDensity 1000;  // rho_f for C_V (required with virtualMass)
    }
    \endverbatim

    | key              | meaning                        | read by          | default          |
    |------------------|--------------------------------|------------------|------------------|
    | force            | momentumExchange or            | loadModel        | momentumExchange |
    |                  | surfaceTraction                |                  |                  |
    | forcingBand      | outer edge of the forcing band | particleStencils | 0.25             |
    |                  | [cells]                        |                  |                  |
    | probeDistance    | probe distance from the        | particleStencils | 1                |
    |                  | surface [cells]                |                  |                  |
    | fluidRadiusRatio | 2D only: the disk's radius / R | particleStencils | 1                |
    | solidWidth       | half-width of phiS [cells]     | solidFraction    | 1                |
    | solidMixture     | phiS enters rho and mu         | solidFraction    | off              |
    | solidViscosity   | mu_s of the mixture [Pa s]     | solidFraction    | the fluid's      |
    | virtualMass      | C_V of the virtual-mass        | loadModel        | 0                |
    |                  | stabilisation                  |                  |                  |
    | referenceDensity | fluid density for C_V [kg/m^3] | loadModel        | (required with   |
    |                  |                                |                  | virtualMass)     |

    A key not in the table is refused, and solidMixture needs virtualMass
    (solidFraction.H).

SourceFiles
    immersedBoundary.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_immersedBoundary_H
#define ekijoka_immersedBoundary_H

#include "particleStencils.H"
#include "solidFraction.H"
#include "directForcing.H"
#include "loadModel.H"

namespace Foam
{
namespace ekijoka
{

class immersedBoundary
{
public:

    //- What the IB carries from one step to the next that is not in a
    //  field: the load not yet sent and the inner momentum of the last step
    using carriedState = carriedLoadState;

private:

    // Private data

        const particleCloud& cloud_;
        bool active_;
        particleStencils stencils_;
        solidFraction solid_;
        directForcing forcing_;
        autoPtr<loadModel> load_;       //!< null when the IB is off

        labelList ids_;                 //!< cloud ids the loads belong to
        scalar nearCellSteps_ = 0, forcingCellSteps_ = 0, steps_ = 0;


    // Private member functions

        //- dict != nullptr, after refusing the keys no part reads
        static bool checked(const dictionary* dict, const fileName& dictFile);

public:

    immersedBoundary
    (
        const fvMesh& mesh,
        const particleCloud& cloud,
        const dictionary* dict,
        const fileName& dictFile
    );


    // Member functions

        bool active() const { return active_; }

        //- Virtual-mass stabilisation: added density C_V rho_ref (0: off)
        scalar virtualMassDensity() const
        {
            return active_ ? load_->virtualMass()*load_->referenceDensity() : 0;
        }

        //- The fluid density of the virtual mass (referenceDensity)
        scalar referenceDensity() const { return load_->referenceDensity(); }

        //- The particles moved: find their cells, phiS and forcing cells.
        //  A particle new to the run (at the start, or inserted; not on a
        //  restart) takes its own fluid along: the cells inside it get its
        //  rigid velocity, and its first load is the buoyancy of the fluid
        //  at rest (the load is lagged one coupling step, see addLoads).
        //  When this rank's set of particles changes (exchange local) the
        //  others keep their state by particle (collective)
        void update
        (
            const volScalarField& rho,
            volVectorField& U,
            const vector& g
        );

        //- solidMixture: phiS enters the density and viscosity
        bool solidMixture() const { return solid_.mixture(); }

        //- solidMixture: rhoP += phiS (rho_p - rhoP); remembers rhoP/rho
        //  for the load (call after every update of rhoP)
        void mixSolidDensity(const volScalarField& rho, volScalarField& rhoP)
        {
            solid_.mixDensity(rho, rhoP);
        }

        //- solidMixture: mu += phiS (mu_s - mu)
        void mixSolidViscosity(volScalarField& mu) const
        {
            solid_.mixViscosity(mu);
        }

        //- HbyA += rAU f in the forcing cells (the forcing as part of H)
        void addForcing(volVectorField& HbyA, const volScalarField& rAU) const
        {
            if (active_) forcing_.addForcing(HbyA, rAU);
        }

        //- After a velocity correction: correct the forcing toward the target
        void correct(volVectorField& U, const volScalarField& rAU, bool final)
        {
            if (active_) forcing_.correct(U, rAU, final);
        }

        //- How a per-particle share is summed over the ranks (the
        //  coupling's exchange, loadModel::setShareSum)
        void setShareSum(std::function<void(scalarField&)> sum)
        {
            if (active_) load_->setShareSum(std::move(sum));
        }

        //- Whether computeLoads reads p and mu (else the solver may pass
        //  volScalarField::null() for them)
        bool needsStress() const
        {
            return active_ && load_->needsStress();
        }

        //- After the PIMPLE loop: this step's load on each particle
        void computeLoads
        (
            const volScalarField& rho,
            const volVectorField& U,
            const volScalarField& p,
            const volScalarField& mu,
            const vector& g
        )
        {
            if (active_) load_->computeLoads(rho, U, p, mu, g);
        }

        //- Add the mean load since the last call to the cloud's loads
        void addLoads(particleCloud& cloud)
        {
            if (active_ && ids_ == cloud.id) load_->addLoads(cloud);
        }

        //- Cell size h [m] (0 when the IB is off)
        scalar cellSize() const { return stencils_.cellSize(); }

        //- The particles' stencils (and the plane of a 2D mesh)
        const particleStencils& stencils() const { return stencils_; }

        //- How far outside a particle's surface its near cells' centres
        //  reach [m] (the band, the probes, phiS; 0 when the IB is off)
        scalar reach() const
        {
            return active_
              ? (max(max(stencils_.band(), stencils_.probe()), solid_.width()) + 1)
               *stencils_.cellSize()
              : 0;
        }

        //- The state carried from one step to the next (restart and last
        //  good state; empty ids when the IB is off)
        void saveState(carriedState& s) const;

        //- Restore it (before the first update, which then keeps it)
        void readState(const dictionary& dict);

        //- Largest |u_target - u| in the forcing cells after the last
        //  pressure projection of the step (all ranks)
        scalar slip() const { return forcing_.slip(); }

        //- Mean number of near and forcing cells per step (collective)
        void printStatistics(Ostream& os) const;
};

} // End namespace ekijoka
} // End namespace Foam

#endif
