/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::probeInterpolation

Description
    The velocity at the immersed boundary's probe points as
    interpolationCellPoint gives it, from the few cells and boundary faces
    around the probes only.

    interpolationCellPoint interpolates in the tetrahedron of the probe's
    cell that holds the probe (cellPointWeight): the value of the cell and
    those of three of the cell's points, which volPointInterpolation builds
    for every point of the mesh. Built in every pressure corrector, those
    point values cost O(points) where the probes need a few per forcing
    cell: the IB's cost per particle grew with the mesh at a fixed number of
    particles.

    Here each point a probe needs gets volPointInterpolation's own weights,
    kept until the particles move (clear, append, update; a point the
    probes needed at the last update keeps the weights it had), and its
    value is summed in each corrector from those weights alone:
      - a point on no wall or other non-coupled patch (the points of a 2D
        mesh's empty front and back included): the inverse distances to the
        centres of its cells (mesh.pointCells()), normalised;
      - a point on a non-coupled, non-empty patch (a wall, an outlet): the
        inverse distances to the centres of the patch's faces around it,
        with U's values on those faces (a wall point takes the wall's
        velocity, not the cells');
      - a point on a processor patch: each rank's share from its own cells
        (or faces), the inverse distances normalised by their sum over all
        ranks that hold the point; the shares are summed over those ranks
        through globalMeshData's map of collocated points, as
        volPointInterpolation does. Each rank cannot know which of its
        processor-patch points another rank's probes need, so while any
        probe of any rank needs one, every processor-patch point's share is
        summed and exchanged in each corrector (O(processor-patch points),
        the size of one halo exchange of the pressure solver);
      - where patches meet, the constraints of pointConstraints
        (constrainCorners), as volPointInterpolation applies them.
    The sums are taken in volPointInterpolation's order, and each probe's
    tetrahedron is found as cellPointWeight finds it (the cell's tetrahedra
    tried in the same order, without the lists it allocates for each
    probe), so the probe velocities are those of interpolationCellPoint bit
    for bit. The debug switch (DebugSwitches { probeInterpolation 1; } in
    controlDict) checks it in every corrector against interpolationCellPoint
    and cellPointWeight themselves and prints the largest difference.

    A mesh with any other constraint or coupled patch (symmetry, wedge,
    cyclic, ...), whose point values OpenFOAM corrects further, is
    interpolated from volPointInterpolation's point values over the whole
    mesh (as interpolationCellPoint does); the solver says so once.

SourceFiles
    probeInterpolation.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_probeInterpolation_H
#define ekijoka_probeInterpolation_H

#include "volFields.H"
#include "barycentric.H"
#include "triFace.H"
#include "Map.H"
#include <vector>

namespace Foam
{
namespace ekijoka
{

class probeInterpolation
{
    // Private data

        const fvMesh& mesh_;

        //- Whether the per-mesh set-up (the fallback test, the constraints,
        //  the processor-patch weights) is done
        bool ready_;

        //- Interpolate through interpolationCellPoint (other constraints)
        bool wholeMesh_;

        //- A probe: the tetrahedron of its cell that holds it (the cell's
        //  centre and a triangle of one of its faces) and its barycentric
        //  weights there, as cellPointWeight finds them
        struct probe
        {
            point position;
            label cell;
            barycentric weights;
            triFace vertices;
        };

        std::vector<probe> probes_;

        //- Per probe, the slots of its three points
        DynamicList<label> probeSlots_;


        // The points the probes need, one slot each

            //- Per mesh point: its slot, or -2 - its slot of the last
            //  update, or -1
            labelList slotOf_;
            DynamicList<label> points_;     //!< mesh point of each slot
            DynamicList<label> reusedSlot_; //!< its last update's slot, or -1
            DynamicList<label> start_;      //!< first weight of each slot
            DynamicList<label> patch_;      //!< per weight: patch, or -1
            DynamicList<label> source_;     //!< cell, or face of patch_
            DynamicList<scalar> weight_;
            DynamicList<label> coupled_;    //!< processor-patch point, or -1
            DynamicList<label> constraint_; //!< patch-patch constraint, or -1

        //- Whether some rank's probe needs a processor-patch point (the
        //  same on all ranks)
        bool syncCoupled_;

        // The slots of the last update, whose weights a point still needed
        // takes over (computed anew: the points new to the probes)

            DynamicList<label> previousPoints_;
            DynamicList<label> previousStart_;
            DynamicList<label> previousPatch_;
            DynamicList<label> previousSource_;
            DynamicList<scalar> previousWeight_;
            DynamicList<label> previousCoupled_;
            DynamicList<label> previousConstraint_;


        // The processor-patch points (coupledPatch of globalMeshData)

            labelList coupledStart_;
            labelList coupledPatch_;
            labelList coupledSource_;
            scalarList coupledWeight_;

        //- pointConstraints' corner constraints, by mesh point
        Map<label> constraintIndex_;

        //- Values of the slots (work space of interpolate)
        mutable vectorField pointValues_;


    // Private member functions

        //- The per-mesh set-up (collective)
        void setUp();

        //- The cells (patch -1) or faces around mesh point pointi that
        //  volPointInterpolation weights it with, and the inverse distances
        //  (not normalised), appended
        void sources
        (
            const label pointi,
            DynamicList<label>& patch,
            DynamicList<label>& source,
            DynamicList<scalar>& weight
        ) const;

        //- sum weight U over [start, end) of these lists
        static vector sum
        (
            const volVectorField& U,
            const label start,
            const label end,
            const UList<label>& patch,
            const UList<label>& source,
            const UList<scalar>& weight
        );

        //- The slot of mesh point pointi (added if new)
        label slot(const label pointi);

        //- The probe values from volPointInterpolation's point values over
        //  the whole mesh (what interpolationCellPoint interpolates)
        void interpolateWholeMesh
        (
            const volVectorField& U,
            vectorField& values
        ) const;

        //- The probe values through interpolationCellPoint and
        //  cellPointWeight themselves (the debug switch's reference)
        void interpolateReference
        (
            const volVectorField& U,
            vectorField& values
        ) const;


public:

    // Declare name of the class and its debug switch
    ClassName("probeInterpolation");


    //- Construct for the mesh (no probes)
    explicit probeInterpolation(const fvMesh& mesh);


    // Member functions

        //- Forget the probes
        void clear();

        //- Add a probe at x in cell celli; its index
        label append(const point& x, const label celli);

        //- Add a probe at x in cell celli, trying first the tetrahedron
        //  (face, base-point triangle) of celli in tetHint, or none if
        //  (-1, -1); tetHint then holds the probe's tetrahedron; its index
        label append(const point& x, const label celli, labelPair& tetHint);

        //- The weights of the points the probes added since clear need
        //  (collective: after the probes of all ranks are added)
        void update();

        //- Number of probes
        label size() const { return label(probes_.size()); }

        //- U at each probe, in the order of append (collective)
        void interpolate(const volVectorField& U, vectorField& values) const;
};

} // End namespace ekijoka
} // End namespace Foam

#endif
