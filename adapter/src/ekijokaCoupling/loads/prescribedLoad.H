/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::prescribedLoad

Description
    A load given in constant/demProperties instead of computed from the flow:
    for checks of the force path and for analysis scenes. On each particle

        F = -weightFactor m g + force,    T = torque

    so weightFactor 1 holds a particle still under gravity and 2 lifts it at
    |g|. The load goes in on the rank that owns the particle's centre only.

Usage
    \verbatim
    prescribedLoad
    {
        weightFactor    1;          // optional, default 0
        force           (0 0 0);    // optional [N]
        torque          (0 0 0);    // optional [N m]
    }
    \endverbatim

SourceFiles
    prescribedLoad.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_prescribedLoad_H
#define ekijoka_prescribedLoad_H

#include "dictionary.H"
#include "particleCloud.H"

namespace Foam
{
namespace ekijoka
{

class prescribedLoad
{
    scalar weightFactor_;
    vector force_;
    vector torque_;

public:

    prescribedLoad(const dictionary& dict, const fileName& dictFile);

    //- Add the load to the particles owned here (owned[i] true)
    void addTo
    (
        particleCloud& cloud,
        const boolList& owned,
        const vector& g
    ) const;

    void print(Ostream& os) const;
};

} // End namespace ekijoka
} // End namespace Foam

#endif
