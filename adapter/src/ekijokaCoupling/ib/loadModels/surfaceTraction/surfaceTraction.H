/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::loadModels::surfaceTraction

Description
    The load as the seed's smoothed-surface traction: the fluid stress
    integrated over the ramp of phiS (solidFraction.H),

        F = -sum (sigma . grad phiS) V,  sigma = -p I + mu (grad u + grad u^T)
        T = the same with r x

    with the full pressure p (p_rgh + rho g h) and the mixture's viscosity.
    The gradient of phiS is the discrete one (not the analytic one): with it
    the sum is a discrete integration by parts of the traction, and a
    hydrostatic pressure gives sum(phiS grad p V) = buoyancy. It carries
    only the load not yet sent from step to step (the restart state's
    momentum lists are empty).

Usage
    \verbatim
    immersedBoundary
    {
        force           surfaceTraction;
    }
    \endverbatim

    No keys of its own (loadModel.H: the keys of all load models).

SourceFiles
    surfaceTraction.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_loadModels_surfaceTraction_H
#define ekijoka_loadModels_surfaceTraction_H

#include "loadModel.H"

namespace Foam
{
namespace ekijoka
{
namespace loadModels
{

class surfaceTraction
:
    public loadModel
{
protected:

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

    TypeName("surfaceTraction");

    surfaceTraction
    (
        const dictionary& dict,
        const fileName& dictFile,
        const particleStencils& stencils,
        const solidFraction& solid,
        const directForcing& forcing
    );


    // Member functions

        //- The traction reads p and mu
        virtual bool needsStress() const { return true; }
};

} // End namespace loadModels
} // End namespace ekijoka
} // End namespace Foam

#endif
