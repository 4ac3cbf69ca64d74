/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::solidFraction

Description
    The solid density function phiS of the resolved particles (written as
    the field phiS) and, optionally, the three-phase mixture it makes of the
    fluid.

    phiS varies linearly over a width w on both sides of the surface,
    centred a little inside it so that it holds the particle's volume
    exactly (see rampCentre): sum(phiS V) = V_p at any resolution, so the
    buoyancy of the momentum-exchange load is right. It weights the fluid
    momentum inside the particle in that load, and its discrete gradient
    is the surface of the surface-traction load (loadModels/).

    The seed's three-phase field (solidMixture on): phiS also enters the
    density of the pressure step and the viscosity,
        rho = phiS rho_p + (1 - phiS) rho_fluid,
        mu  = phiS mu_s  + (1 - phiS) mu_fluid   (mu_s: solidViscosity),
    so the pressure accelerates the solid with its own inertia. Its weight
    is not put on the grid (LIGGGHTS applies m g; see densitySmoothing.H);
    momentumExchange.H gives the load that goes with it. Measured on the ten
    Cate E2 sphere over 0.8 s against the default: -7.1 % (the default
    -3.2 %) in terminal speed at d/h 4, -5.3 % (-1.1 %) at d/h 6: the ramp
    outside the surface puts solid inertia into cells that move with the
    fluid. Without virtual mass the load grew (to 3.4 times the weight in
    0.26 s; cause not found), so it is required (immersedBoundary.C). Off
    by default.

Usage
    In the immersedBoundary sub-dictionary of constant/demProperties:
    \verbatim
    immersedBoundary
    {
        solidWidth      1;      // w of phiS on each side (cells)
        solidMixture    off;    // on: phiS enters rho and mu (the seed)
        solidViscosity  1e-3;   // mu_s [Pa s] (default: the fluid's)
    }
    \endverbatim

    | key            | meaning                        | type   | required | default     |
    |----------------|--------------------------------|--------|----------|-------------|
    | solidWidth     | half-width of phiS [cells]     | scalar | no       | 1           |
    | solidMixture   | phiS enters rho and mu         | Switch | no       | off         |
    | solidViscosity | mu_s of the mixture [Pa s],    | scalar | no       | the fluid's |
    |                | only with solidMixture on      |        |          |             |

SourceFiles
    solidFraction.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_solidFraction_H
#define ekijoka_solidFraction_H

#include "particleStencils.H"

namespace Foam
{
namespace ekijoka
{

class solidFraction
{
    // Private data

        const particleStencils& stencils_;
        scalar width_;                  //!< w, in cells
        bool mixture_;                  //!< phiS enters rho and mu
        scalar viscosity_;              //!< mu_s [Pa s] (< 0: the fluid's)
        volScalarField phiS_;
        scalarField mixRatio_;          //!< per near cell: rho/rho_fluid


    // Private member functions

        //- Radius at which phiS = 1/2, so that phiS holds the particle volume
        scalar rampCentre(const scalar R) const;

        //- phiS at signed distance d from the surface of a particle of
        //  radius R whose ramp is centred at radius centre (rampCentre(R))
        scalar ramp(const scalar d, const scalar R, const scalar centre) const;

public:

    //- Read the keys from dict (nullptr: the IB is off)
    solidFraction
    (
        const particleStencils& stencils,
        const dictionary* dict,
        const fileName& dictFile
    );


    // Member functions

        //- w [cells]
        scalar width() const { return width_; }

        //- solidMixture: phiS enters the density and viscosity
        bool mixture() const { return mixture_; }

        const volScalarField& phiS() const { return phiS_; }

        //- After the stencils moved: phiS in the new near cells
        void update();

        //- The inner momentum's mass per volume in cell c: the fluid inside
        //  the particle, or with solidMixture the solid phiS rho_p
        scalar innerDensity(const label c, const volScalarField& rho) const
        {
            return phiS_[c]
               *(mixture_ ? stencils_.cloud().density[stencils_.nearest(c)] : rho[c]);
        }

        //- The mixture's density over the fluid's in near cell i (the
        //  index in stencils.cells()) since the last mixDensity; 1 without
        //  solidMixture
        scalar mixRatio(const label i) const
        {
            return mixture_ && mixRatio_.size() == stencils_.cells().size()
                ? mixRatio_[i] : 1;
        }

        //- solidMixture: rhoP += phiS (rho_p - rhoP); remembers rhoP/rho
        //  for the load (call after every update of rhoP)
        void mixDensity(const volScalarField& rho, volScalarField& rhoP);

        //- solidMixture: mu += phiS (mu_s - mu)
        void mixViscosity(volScalarField& mu) const;
};

} // End namespace ekijoka
} // End namespace Foam

#endif
