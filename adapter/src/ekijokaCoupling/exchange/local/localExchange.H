/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::localExchange

Description
    Each rank holds only the particles near its own cells. LIGGGHTS runs in
    the same processes, so a rank reads the atoms it holds in LIGGGHTS where
    they live (atom->x, v, omega, radius, density, tag of its nlocal atoms:
    no gather) and sends each of them to the ranks whose cells it may reach;
    the loads computed on a rank for a particle held by another go back to
    that rank, summed there, and are written into fix couple/cfd/force's
    dragforce and hdtorque of its own atoms. The bytes a rank sends and
    receives follow the particles near its boundaries, not the number of
    particles; there are no arrays of the largest tag (deleted particles
    and gaps in the tags cost nothing).

    A rank keeps particle p when the box of half-width R + halo + margin
    around p's centre overlaps the bounding box of its cells (halo: the
    IB's reach, setHalo; margin: one cell, for the motion over a coupling
    interval), and always the particles LIGGGHTS holds on it (it adds their
    own loads: prescribed load, virtual mass). A particle that had cells on
    a rank at the last coupling step must stay there one more (its inner
    momentum there goes to zero in the momentum-exchange load): if one moved
    past the margin it is fetched by tag (one collective of the tags
    missing, rare; counted and reported at the end).

    LIGGGHTS's decomposition: with OpenFOAM's simple decomposition (n Px Py
    Pz) the coupling gives LIGGGHTS "processors Px Py Pz" before the deck
    (demCoupling), so that its uniform cuts of its box coincide with
    OpenFOAM's when the two boxes are the same and the cells uniform; each
    rank then holds in LIGGGHTS the particles whose cells it has, and only
    those within the halo of a cut are sent. Where they do not coincide
    (another decomposition method, another box, or the deck's own
    processors command) the exchange is as correct, and sends more.

    Outside the mesh: a particle held here whose centre is in none of this
    rank's cells counts as inside when it is in another rank's bounding box
    (exact for box meshes; allToAll asks every rank's cells).

Usage
    constant/demProperties:
    \verbatim
    exchange    local;
    \endverbatim

    Needs in the deck: fix couple/cfd ... mpi and fix couple/cfd/force (its
    dragforce and hdtorque), as allToAll.

SourceFiles
    localExchange.C
    localExchangeDecomposition.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_localExchange_H
#define ekijoka_localExchange_H

#include "particleExchange.H"
#include "boundBox.H"
#include <string>

namespace Foam
{
namespace ekijoka
{

class localExchange
:
    public particleExchange
{
    // Private data

        //- The bounding box of every rank's cells
        List<boundBox> rankBoxes_;
        scalar halo_;               //!< the IB's reach outside a surface [m]
        scalar margin_;             //!< room for the motion [m]

        label previousMaxTag_;      //!< largest tag at the last receive
        boolList owned_;            //!< per cloud index: held here in LIGGGHTS
        labelList ownerRank_;       //!< per cloud index: the rank holding it

        // The last receive's particles that may have had cells here
        labelList keptIds_;
        vectorField keptPositions_;
        scalarField keptRadii_;
        label fetched_;             //!< particles fetched by tag


    // Private member functions

        //- Whether a sphere at x of radius r, grown by reach, overlaps rank
        //  proci's cells' bounding box
        bool reaches
        (
            const point& x,
            const scalar r,
            const scalar reach,
            const label proci
        ) const;

        //- This rank's LIGGGHTS atoms as rows (tag, x, v, omega, r, rho),
        //  those with a tag in wanted only (nullptr: all)
        void ownRows
        (
            DynamicList<scalar>& rows,
            const labelHashSet* wanted
        ) const;

public:

    TypeName("local");

    //- After the deck's set-up: says whether LIGGGHTS's sub-boxes are
    //  OpenFOAM's (collective)
    localExchange(liggghtsDriver& dem, const fvMesh& mesh);

    //- The LIGGGHTS processors command that follows OpenFOAM's simple
    //  decomposition of system/decomposeParDict, or empty (serial, another
    //  method, or a grid that does not match the ranks: a note says so)
    static std::string processorsCommand(const Time& runTime);


    // Member functions

        void receive(particleCloud& cloud) override;

        void send(const particleCloud& cloud) override;

        bool local() const override { return true; }

        const boolList& owned() const override { return owned_; }

        void sumShares
        (
            const particleCloud& cloud,
            scalarField& values
        ) const override;

        bool inOtherRank(const point& p) const override;

        void setHalo(const scalar reach, const scalar margin) override;

        void report(Ostream& os) const override;
};

} // End namespace ekijoka
} // End namespace Foam

#endif
