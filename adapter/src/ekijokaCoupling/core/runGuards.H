/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::runGuards

Description
    Checks of the fluid after every time step and the last good state.

    A step passes when every registered volScalarField and volVectorField is
    finite and no cell velocity exceeds maxVelocity. The fields of the last
    step that passed are kept in memory (copies of every written volume and
    surface field), so that a run stopped at step n writes the fluid of step
    n - 1, not the broken one, into that step's time directory (with its
    uniform/time, so that startFrom latestTime restarts from it).

    The velocity bound: by default 10 (sqrt(2 |g| L) + U0), L the diagonal of
    the mesh's bounding box and U0 the largest speed at the start (cells,
    boundary values and particles). Energy conservation bounds a flow driven
    by gravity and its initial state by sqrt(2 |g| L) + U0; the factor 10
    leaves room for jets and splashes (a few times the impact speed), while a
    numerical blow-up grows geometrically and passes it within a few steps.

Usage
    In constant/demProperties (optional):
    \verbatim
    guards { maxVelocity 20; }     // [m/s]
    \endverbatim

SourceFiles
    runGuards.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_runGuards_H
#define ekijoka_runGuards_H

#include "volFields.H"
#include "surfaceFields.H"
#include "PtrList.H"

namespace Foam
{
namespace ekijoka
{

class runGuards
{
    // Private data

        const fvMesh& mesh_;
        scalar maxVelocity_;

        // The last step that passed
        scalar goodTime_;
        label goodIndex_;
        scalar goodDeltaT_;
        scalar goodDeltaT0_;
        PtrList<volScalarField> scalars_;
        PtrList<volVectorField> vectors_;
        PtrList<surfaceScalarField> fluxes_;


    // Private member functions

        //- What checkFluid found and where (collective)
        string describeFault() const;

public:

    //- particleSpeed: the largest particle speed at the start; restored:
    //  the bound of the run this one restarts (0: none), so that a restart
    //  keeps the bound of the unstopped run
    runGuards
    (
        const fvMesh& mesh,
        const dictionary* dict,
        const fileName& dictFile,
        const vector& g,
        const scalar particleSpeed,
        const scalar restored
    );


    // Member functions

        scalar maxVelocity() const { return maxVelocity_; }

        //- Empty if the fluid is fine, else what is wrong and where (the
        //  same on every rank; collective)
        string checkFluid() const;

        //- Keep the current step as the last good one
        void keep();

        word goodTimeName() const;
        label goodIndex() const { return goodIndex_; }

        //- Write the kept fields (and uniform/time) into their time directory
        void writeGood() const;

        //- The cell holding point p on this rank, as "cell N" (global index)
        //  with its centre, or empty
        string describeCell(const point& p) const;
};

} // End namespace ekijoka
} // End namespace Foam

#endif
