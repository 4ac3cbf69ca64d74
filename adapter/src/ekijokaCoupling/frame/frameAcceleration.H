/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::frameAcceleration

Description
    The acceleration a(t) of a shaken container, carried from the fluid to
    the grains: the particles feel the same motion as the fluid around them.

    The fluid is shaken by OpenFOAM's own fvOption (system/fvOptions or
    constant/fvOptions):
        shaking
        {
            type                tabulatedAccelerationSource;
            timeDataFileName    "<constant>/acceleration.dat";
        }
    which sets g = g0 - a(t) in every step, so p_rgh stays hydrostatic in the
    container's frame. Here the same table is read with the same spline
    (interpolateSplineXY), so at the time of a step both codes use one value.
    The coupling then gives each particle the frame's inertial force
    -(m + m_V) a(t) over the DEM run of that step (LIGGGHTS keeps the deck's
    constant fix gravity) and takes g0 - a(t) for the virtual-mass term.

    Why the frame and not a moving mesh: a rigid translation of the whole
    container is exactly a uniform body force in its frame; the mesh does not
    move, so no cell or particle is relocated, and LIGGGHTS's walls and
    OpenFOAM's patches stay where they are.

    Only translations: a table with a rotation (Omega or dOmega/dt not zero)
    is refused, because its Coriolis and centrifugal forces on the grains
    are not carried.

SourceFiles
    frameAcceleration.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_frameAcceleration_H
#define ekijoka_frameAcceleration_H

#include "fvMesh.H"
#include "scalarField.H"
#include "vectorField.H"

namespace Foam
{
namespace ekijoka
{

class frameAcceleration
{
    // Private data

        fileName dictFile_;     //!< fvOptions as the user wrote it
        word entry_;            //!< its tabulatedAccelerationSource entry
        scalarField times_;
        vectorField values_;    //!< linear acceleration at times_


    // Private member functions

        void readTable(const dictionary& coeffs);

public:

    //- Read the mesh's fvOptions; inactive without a
    //  tabulatedAccelerationSource
    explicit frameAcceleration(const fvMesh& mesh);


    // Member functions

        bool active() const { return !times_.empty(); }

        //- The container's acceleration at time t (zero when inactive);
        //  one-line error outside the table
        vector value(const scalar t) const;

        //- Say what shakes (Info)
        void print() const;
};

} // End namespace ekijoka
} // End namespace Foam

#endif
