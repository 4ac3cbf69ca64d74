/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::loadModels::momentumExchange

Description
    The load as the momentum the forcing exchanges with the fluid (the
    default load model): the reaction to the force density f, the change
    of the fluid momentum inside the particle, and the weight of that fluid
    (Kempe & Froehlich 2012),

        F = -sum f V + d/dt sum phiS rho u V - sum phiS rho g V,
        T = -sum r x f V + d/dt sum r x phiS rho u V

    over the near cells of each particle (r from its centre; the buoyancy has
    no torque about a sphere's centre, and its cells' share would give one
    where particles share the ramp: left out). The inner momentum, weighted by
    phiS (solidFraction.H), keeps light particles stable. The weight term
    is scaled by V_p / sum(phiS V) per particle: a cell takes the ramp of
    its nearest particle only, so where the ramps of touching particles
    overlap sum(phiS V) falls short of V_p (0.86 V_p in a packed 3D bed at
    d/h 4, upwardSeepage); alone the ratio is 1. A particle's cells may be
    on several ranks: sum(phiS V) is summed over them by particle, by the
    exchange (particleExchange::sumShares; with exchange local the ranks
    hold different particles, so a sum of the lists by index would add
    other particles' volumes).

    With solidMixture (solidFraction.H) the pressure step accelerates a
    mixture of density rho_mix = phiS rho_p + (1 - phiS) rho_fluid: the
    force density the forcing applies to it is (rho_mix/rho_fluid) f and
    the inner momentum is the solid's:

        F = -sum (rho_mix/rho_fluid) f V + d/dt sum phiS rho_p u V
            - sum phiS rho_fluid g V,

    in which the particle's own m a cancels between the first two terms
    (on paper: the forced cells' fluid and the unforced ramp are left out).

    The inner momentum of the last step is carried to the next (restart,
    last good state); a state written by surfaceTraction has none and is
    refused.

Usage
    \verbatim
    immersedBoundary
    {
        force           momentumExchange;
    }
    \endverbatim

    No keys of its own (loadModel.H: the keys of all load models).

SourceFiles
    momentumExchange.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_loadModels_momentumExchange_H
#define ekijoka_loadModels_momentumExchange_H

#include "loadModel.H"

namespace Foam
{
namespace ekijoka
{
namespace loadModels
{

class momentumExchange
:
    public loadModel
{
    // Private data

        //- The inner momentum of the last step, per particle
        vectorField momentum0_, angMomentum0_;


    // Private member functions

        //- The momentum of the fluid (or solid) inside each particle
        void innerMomentum
        (
            const volScalarField& rho,
            const volVectorField& U,
            vectorField& P,
            vectorField& L
        ) const;

protected:

        virtual void startModel
        (
            const volScalarField& rho,
            const volVectorField& U,
            const labelList& from,
            const boolList& fresh
        );

        virtual void stepLoad
        (
            const volScalarField& rho,
            const volVectorField& U,
            const volScalarField& p,
            const volScalarField& mu,
            const vector& g,
            vectorField& F,
            vectorField& T
        );

public:

    TypeName("momentumExchange");

    momentumExchange
    (
        const dictionary& dict,
        const fileName& dictFile,
        const particleStencils& stencils,
        const solidFraction& solid,
        const directForcing& forcing
    );


    // Member functions

        virtual void saveState(carriedLoadState& s) const;
        virtual void readState(const dictionary& dict);
};

} // End namespace loadModels
} // End namespace ekijoka
} // End namespace Foam

#endif
