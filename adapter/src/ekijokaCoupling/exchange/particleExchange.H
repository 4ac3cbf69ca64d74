/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::particleExchange

Description
    Moves particle state from LIGGGHTS into the particleCloud and this rank's
    share of the loads back, once per coupling step. Two implementations:
    allToAll (every rank holds every particle) and local (each rank holds
    the particles near its cells, localExchange.H).

    Selected in constant/demProperties:
    \verbatim
        exchange    allToAll;   // default; or local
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
#include "fvMesh.H"

namespace Foam
{
namespace ekijoka
{

class particleExchange
{
protected:

        liggghtsDriver& dem_;
        const fvMesh& mesh_;

public:

    TypeName("particleExchange");

    declareRunTimeSelectionTable
    (
        autoPtr,
        particleExchange,
        driver,
        (liggghtsDriver& dem, const fvMesh& mesh),
        (dem, mesh)
    );

    particleExchange(liggghtsDriver& dem, const fvMesh& mesh)
    :
        dem_(dem), mesh_(mesh)
    {}

    //- Select by name; unknown names fail with the list of valid ones
    static autoPtr<particleExchange> New
    (
        const word& name,
        liggghtsDriver& dem,
        const fvMesh& mesh,
        const fileName& dictFile
    );

    virtual ~particleExchange() = default;


    // Member functions

        //- Fill the cloud with the current LIGGGHTS particles
        virtual void receive(particleCloud& cloud) = 0;

        //- Send this rank's share of force and torque (the shares are summed)
        virtual void send(const particleCloud& cloud) = 0;

        //- Whether a rank holds only the particles near its cells (then
        //  owned() says which of them this rank answers for)
        virtual bool local() const { return false; }

        //- local: per cloud index, whether this rank holds the particle in
        //  LIGGGHTS (exactly one rank does)
        virtual const boolList& owned() const
        {
            static const boolList none;
            return none;
        }

        //- Per cloud index, this rank's share of a value (a sum over its
        //  cells): made the sum over all ranks, on every rank that has a
        //  share (collective; a rank with no share may keep its zero). The
        //  default, for a cloud that is the same on every rank (allToAll),
        //  sums the lists; local sends the shares to the rank holding the
        //  particle and the sums back
        virtual void sumShares
        (
            const particleCloud& cloud,
            scalarField& values
        ) const;

        //- local: whether point p is in another rank's part of the mesh
        //  (its bounding box)
        virtual bool inOtherRank(const point& p) const { return false; }

        //- local: how far outside its cells a rank keeps a particle's
        //  surface [m]: the IB's reach (near cells, band, phiS) and a
        //  margin for the motion over a coupling interval
        virtual void setHalo(const scalar reach, const scalar margin) {}

        //- What the exchange has to say at the end of the run (collective)
        virtual void report(Ostream& os) const {}
};

} // End namespace ekijoka
} // End namespace Foam

#endif
