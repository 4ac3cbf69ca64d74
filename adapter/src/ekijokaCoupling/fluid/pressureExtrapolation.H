/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::pressureExtrapolation

Description
    The first guess of a time step's pressure, extrapolated linearly from the
    last two steps' solutions:

        p* = p^n + (dt^{n+1}/dt^n) (p^n - p^{n-1})

    Only the guess changes: the linear solver starts from p* instead of p^n,
    and the final corrector converges to the same tolerance either way.

    Why: a flow with resolved particles moves everywhere, and its pressure
    changes from step to step, while the first corrector is solved only to
    relTol (0.05 in the cases). From p^n its solve leaves most of that change
    unsolved and the final corrector must remove it; from p* the first
    corrector starts about twenty times closer (measured on particleBlock,
    0.1 s: initial residual 2e-4 against 5e-3), the final one needs 2-3 GAMG
    cycles instead of 5-6, and the first corrector's velocity is closer to
    the converged one (particles 1.5e-3 m/s rms from a run solved to 1e-12
    instead of 2.8e-3).

    p^{n-1} is kept as the field <p>Prev, written with the others, so that a
    resumed run continues the one that stopped (and the guards' last good
    state has it); a start without it takes p^{n-1} = p^n (no extrapolation
    in the first step).

Usage
    system/fvSolution:
    \verbatim
    PIMPLE
    {
        pressureExtrapolation yes;  // default: yes with resolved particles
                                    // (an active immersed boundary), else no
    }
    \endverbatim
    With no, or without particles by default, the solver's pressure is that
    of the upstream solver step for step.

SourceFiles
    pressureExtrapolation.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_pressureExtrapolation_H
#define ekijoka_pressureExtrapolation_H

#include "volFields.H"

namespace Foam
{
namespace ekijoka
{

class pressureExtrapolation
{
    // Private data

        volScalarField& p_;

        //- p^{n-1}, when on
        autoPtr<volScalarField> previous_;


public:

    // Constructors

        //- From the solver's pressure, its PIMPLE dictionary and the
        //  default (whether the immersed boundary is active)
        pressureExtrapolation
        (
            volScalarField& p,
            const dictionary& pimpleDict,
            const bool byDefault
        );


    // Member functions

        bool active() const
        {
            return previous_.valid();
        }

        //- At the start of a time step (after ++runTime), before its first
        //  pressure solve: p <- p*, and keep p^n
        void predict(const Time& runTime);
};

} // End namespace ekijoka
} // End namespace Foam

#endif
