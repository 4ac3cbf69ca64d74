/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::immersedBoundary

Description
    Direct-forcing immersed boundary for the resolved particles (Mohd-Yusof
    1997; the seed's normal-line interpolation), the solid density function
    and the hydrodynamic load on each particle.

    Cells near particle p (the centres in the particle's box, from the bins
    of cellLocator) get the signed distance d = |x - x_p| - R to the
    nearest surface. Forcing cells are those with d < band:
      - d <= 0: the target is the rigid velocity u_p + omega x r;
      - 0 < d < band: the target lies on the line from the surface point
        x_s = x_p + R n (velocity u_s) to a probe x_s + l n in the fluid:
        u_t = u_s + (d/l)(u(x_probe) - u_s), one formula on both sides.
    The force density f (N/m^3) enters HbyA in the pressure equation, so the
    projected velocity sees it; after each pressure corrector the forcing is
    corrected by (u_t - u)/rAU (multi-direct forcing), and on the last
    corrector U is set to the target in the forcing cells.

    The solid density function phiS varies linearly over a width w on both
    sides of the surface, centred a little inside it so that it holds the
    particle's volume exactly (see rampCentre). It weights the
    fluid momentum inside the particle in the momentum-exchange load
    (Kempe & Froehlich 2012), which keeps light particles stable:

        F = -sum f V + d/dt sum phiS rho u V - sum phiS rho g V
        T = the same with r x

    (momentumExchange, the default), or the seed's smoothed-surface traction
        F = -sum (sigma . grad phiS) V,  sigma = -p I + mu (grad u + grad u^T)
    with the full pressure p (surfaceTraction). Each rank sums over its own
    cells only; the exchange adds the shares of all ranks. The load is
    averaged over the CFD steps of a coupling interval.

    2D meshes (one cell thick, empty front and back): distances are taken
    in the plane, so a particle is a disk (a cylinder of the mesh's
    thickness t) for the fluid, while LIGGGHTS moves a sphere of the same
    radius and density. The load sent is scaled by the mass ratio
    m_sphere/m_disk = 4R/(3t) (torque: by the inertia ratio, 0.8 of that),
    so that the sphere accelerates as the disk would; a neutrally buoyant
    disk stays neutrally buoyant. Contacts are those of the spheres.

    The seed's three-phase field (solidMixture on): phiS also enters the
    density of the pressure step and the viscosity,
        rho = phiS rho_p + (1 - phiS) rho_fluid,
        mu  = phiS mu_s  + (1 - phiS) mu_fluid   (mu_s: solidViscosity),
    so the pressure accelerates the solid with its own inertia. Its weight
    is not put on the grid (LIGGGHTS applies m g; see densitySmoothing.H).
    The force density the forcing applies to the mixture is (rho/rho_fluid) f
    and the inner momentum is the solid's:
        F = -sum (rho/rho_fluid) f V + d/dt sum phiS rho_p u V
            - sum phiS rho_fluid g V,
    in which the particle's own m a cancels between the first two terms
    (on paper: the forced cells' fluid and the unforced ramp are left out).
    Measured on the ten Cate E2 sphere over 0.8 s against the default:
    -7.1 % (the default -3.2 %) in terminal speed at d/h 4, -5.3 % (-1.1 %)
    at d/h 6: the ramp outside the surface puts solid inertia into cells
    that move with the fluid. Without virtual mass the load grew (to 3.4
    times the weight in 0.26 s; cause not found), so it is required. Off by
    default.

    Disks that touch close the pore between them: in a dense 2D bed the
    water is trapped, and the forcing of the compacting bed fights the
    incompressibility (a 300-grain bed blew up). fluidRadiusRatio c < 1 lets
    the fluid see disks of radius c R (the reduced hydraulic radius of 2D
    DEM-fluid studies of porous media), the load scaled by the mass ratio of
    the sphere to that disk, 4R/(3 c^2 t) (torque: 0.8/c^2 of that). Touching
    disks then keep a gap of 2(1 - c)R: c <= 1 - h/d leaves a cell of water
    (at d/h = 4, 0.75: the bed came to rest with 0.7 and kept stirring at
    0.3 of its settling speed with 0.8).

Usage
    In constant/demProperties:
    \verbatim
    immersedBoundary
    {
        force           momentumExchange;   // or surfaceTraction
        forcingBand     0.25;   // forcing cells reach d < band (cells)
        probeDistance   1;      // l, from the surface (cells)
        solidWidth      1;      // w of phiS on each side (cells)
        solidMixture    off;    // on: phiS enters rho and mu (the seed)
        solidViscosity  1e-3;   // mu_s [Pa s] (default: the fluid's)
        virtualMass     1.5;    // C_V (optional; 0 = off)
        referenceDensity 1000;  // rho_f for C_V (required with virtualMass)
    }
    \endverbatim

    | key           | meaning                               | default |
    |---------------|---------------------------------------|---------|
    | force         | momentumExchange or surfaceTraction   | momentumExchange |
    | forcingBand   | outer edge of the forcing band [cells]| 0.25    |
    | probeDistance | probe distance from surface [cells]   | 1       |

    The defaults come from the ten Cate E2 settling sphere at d/h = 6: a band
    of one cell with the probe at 1.5 cells drags a shell of fluid along (the
    sphere settled 13 % slow at 0.2 s); half a cell with the probe at one cell
    was within 5 % of the experiment. The interior cells are all forced, so
    the body stays closed however thin the band.
    | solidWidth    | half-width of phiS [cells]            | 1       |
    | solidMixture  | phiS enters rho and mu                | off     |
    | solidViscosity | mu_s of the mixture [Pa s]           | the fluid's |
    | fluidRadiusRatio | 2D only: the disk's radius / R     | 1       |
    | virtualMass   | C_V of the virtual-mass stabilisation | 0       |
    | referenceDensity | fluid density for C_V [kg/m^3]     | (required with virtualMass) |

    Virtual-mass stabilisation (Schwarz, Kempe & Froehlich 2015): the load
    is explicit (computed in one step, applied in the next), so the part of
    it that answers the particle's own acceleration (the fluid the forcing
    drags along: added mass, and at coarse resolution the forcing band) acts
    one step late; it grows when that mass exceeds the particle's. With C_V,
    LIGGGHTS integrates the mass m + C_V rho_ref V and we send
    F + C_V rho_ref V (a_lag - g), which is the same equation of motion up to
    the lag of the added term; stable while m_a < m + 2 C_V rho_ref V. The
    contact inertia is that of the heavier mass: collisions last longer.

SourceFiles
    immersedBoundary.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_immersedBoundary_H
#define ekijoka_immersedBoundary_H

#include "volFields.H"
#include "cellPointWeight.H"
#include "particleCloud.H"
#include <vector>

namespace Foam
{
namespace ekijoka
{

class immersedBoundary
{
public:

    enum class forceMethod { momentumExchange, surfaceTraction };

    //- What the IB carries from one step to the next that is not in a
    //  field: the load not yet sent and the inner momentum of the last step
    struct carriedState
    {
        labelList ids;
        vectorField impulse, angularImpulse;
        scalar impulseTime = 0;
        vectorField momentum, angularMomentum;

        //- As the sub-dictionary immersedBoundary (readState reads it)
        void write(Ostream& os) const;
    };

private:

    // Private data

        const fvMesh& mesh_;
        const particleCloud& cloud_;
        bool active_;
        forceMethod method_;
        scalar band_, probe_, width_;   //!< in cells
        scalar h_;                      //!< cell size [m]
        scalar virtualMass_;            //!< C_V of the stabilisation
        scalar referenceDensity_;       //!< rho_f of the stabilisation
        scalar radiusRatio_;            //!< radius the fluid sees / DEM radius
        bool solidMixture_;             //!< phiS enters rho and mu
        scalar solidViscosity_;         //!< mu_s [Pa s] (< 0: the fluid's)
        label emptyDir_;                //!< -1 in 3D

        volVectorField f_;              //!< forcing density [N/m^3]
        volScalarField phiS_;           //!< solid density function
        volVectorField Utarget_;

        // Near-particle cells of this rank
        DynamicList<label> cells_;      //!< cells within reach of a particle
        scalarField mixRatio_;          //!< per cells_: rho/rho_fluid (solidMixture)
        labelList nearest_;             //!< per mesh cell: particle, or -1
        scalarField dist_;              //!< per mesh cell: signed distance
        DynamicList<label> forcing_;    //!< cells with d < band
        DynamicList<label> probeCell_;  //!< per forcing cell (-1: off-rank)
        DynamicList<point> probePoint_;
        std::vector<cellPointWeight> probeWeights_;  //!< of on-rank probes

        // Probe points on another rank (parallel): each rank asks all the
        // others for the velocity at its off-rank probes
        labelList remoteProbe_;         //!< per forcing cell: request, or -1
        label nRequests_;               //!< requests of all ranks
        DynamicList<label> servedRequest_;  //!< requests this rank answers
        std::vector<cellPointWeight> servedWeights_;

        // Per particle (this rank's share)
        vectorField momentum0_, angMomentum0_;
        vectorField impulse_, angImpulse_;
        scalar impulseTime_;
        labelList ids_;                 //!< cloud ids the arrays belong to
        vectorField located_;           //!< positions the cells were found for
        scalar lastSlip_;
        scalar nearCellSteps_ = 0, forcingCellSteps_ = 0, steps_ = 0;
        vectorField startForce_;        //!< load before the first step


    // Private member functions

        vector relative(const vector& r) const;

        //- The radius of particle p as the fluid sees it
        scalar fluidRadius(const label p) const
        {
            return radiusRatio_*cloud_.radius[p];
        }

        //- The inner momentum's mass per volume in cell c: the fluid inside
        //  the particle, or with solidMixture the solid phiS rho_p
        scalar innerDensity(const label c, const volScalarField& rho) const
        {
            return phiS_[c]*(solidMixture_ ? cloud_.density[nearest_[c]] : rho[c]);
        }

        //- Radius at which phiS = 1/2, so that phiS holds the particle volume
        scalar rampCentre(const scalar R) const;

        //- phiS at signed distance d from the surface of a particle of
        //  radius R whose ramp is centred at radius centre (rampCentre(R))
        scalar solidFraction(const scalar d, const scalar R, const scalar centre)
            const;
        void locateCells();

        //- Number the off-rank probes of all ranks and find the ones whose
        //  cell is on this rank (collective; after locateCells)
        void findRemoteProbes();
        void innerMomentum(const volScalarField& rho, const volVectorField& U,
            vectorField& P, vectorField& L) const;
        void computeTargets(const volVectorField& U);

        //- Add a load on the disks/spheres of the fluid to the cloud's
        void addScaled
        (
            particleCloud& cloud,
            const vectorField& F,
            const vectorField& T
        ) const;

        //- New particles: the fluid inside moves with them, and the load of
        //  their first coupling interval is the buoyancy -sum(phiS rho g V)
        void startParticles
        (
            const volScalarField& rho,
            volVectorField& U,
            const vector& g
        );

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
            return virtualMass_*referenceDensity_;
        }

        //- The particles moved: find their cells, phiS and forcing cells.
        //  A particle new to the run (at the start, or inserted; not on a
        //  restart) takes its own fluid along: the cells inside it get its
        //  rigid velocity, and its first load is the buoyancy of the fluid
        //  at rest (the load is lagged one coupling step, see addLoads)
        void update
        (
            const volScalarField& rho,
            volVectorField& U,
            const vector& g
        );

        //- solidMixture: phiS enters the density and viscosity
        bool solidMixture() const { return solidMixture_; }

        //- solidMixture: rhoP += phiS (rho_p - rhoP); remembers rhoP/rho
        //  for the load (call after every update of rhoP)
        void mixSolidDensity(const volScalarField& rho, volScalarField& rhoP);

        //- solidMixture: mu += phiS (mu_s - mu)
        void mixSolidViscosity(volScalarField& mu) const;

        //- HbyA += rAU f in the forcing cells (the forcing as part of H)
        void addForcing(volVectorField& HbyA, const volScalarField& rAU) const;

        //- After a velocity correction: correct the forcing toward the target
        void correct(volVectorField& U, const volScalarField& rAU, bool final);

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

        //- Cell size h [m] (0 when the IB is off)
        scalar cellSize() const { return h_; }

        //- The state carried from one step to the next (restart and last
        //  good state; empty ids when the IB is off)
        void saveState(carriedState& s) const;

        //- Restore it (before the first update, which then keeps it)
        void readState(const dictionary& dict);

        //- Largest |u_target - u| in the forcing cells after the last
        //  pressure projection of the step (all ranks)
        scalar slip() const { return lastSlip_; }

        //- Mean number of near and forcing cells per step (collective)
        void printStatistics(Ostream& os) const;
};

} // End namespace ekijoka
} // End namespace Foam

#endif
