/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::particleExchange

Description
    Moves particle state from LIGGGHTS into the particleCloud and this rank's
    share of the loads back, once per coupling step. The one interface that a
    locality-aware exchange (only the particles near a rank's sub-domain) can
    implement later without touching the solver.

    Selected in constant/demProperties:
    \verbatim
        exchange    allToAll;   // default
    \endverbatim

SourceFiles
    particleExchange.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_particleExchange_H
#define ekijoka_particleExchange_H

#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "particleCloud.H"
#include "liggghtsDriver.H"

namespace Foam
{
namespace ekijoka
{

class particleExchange
{
protected:

        liggghtsDriver& dem_;

public:

    TypeName("particleExchange");

    declareRunTimeSelectionTable
    (
        autoPtr,
        particleExchange,
        driver,
        (liggghtsDriver& dem),
        (dem)
    );

    explicit particleExchange(liggghtsDriver& dem) : dem_(dem) {}

    //- Select by name; unknown names fail with the list of valid ones
    static autoPtr<particleExchange> New
    (
        const word& name,
        liggghtsDriver& dem,
        const fileName& dictFile
    );

    virtual ~particleExchange() = default;


    // Member functions

        //- Fill the cloud with the current LIGGGHTS particles
        virtual void receive(particleCloud& cloud) = 0;

        //- Send this rank's share of force and torque (the shares are summed)
        virtual void send(const particleCloud& cloud) = 0;
};

} // End namespace ekijoka
} // End namespace Foam

#endif
