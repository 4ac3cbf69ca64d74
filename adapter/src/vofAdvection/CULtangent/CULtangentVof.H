/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::CULtangentVof

Description
    vofAdvection method CULtangent: the seed's sharp tangent (tanh-family)
    interface, made conservative. Each face flux is the volume that the
    upwind cell's tanh profile (multi-dimensional THINC) puts through the
    face in the step, on CUL's directional sweeps with Weymouth & Yue's
    dilatation term, so that every sweep is conservative and bounded.

    Why THINC and not the tangent transformation: advecting H = tan(pi
    (alpha - 1/2)) with CUL is sharp because an arctan-like profile maps to
    a linear H, but it is not conservative (bench-vof: 1-10 % of Zalesak's
    disk and up to 91 % of the vortex's lost), and the volume correction of
    the previous version of this class kept the volume by changing the
    interface cells' alpha and lost the shape (Zalesak E1 0.11 on every
    mesh). A correction that moves volume along the normal would still
    have to put back losses of that size every run. THINC keeps the same
    family of profile (a tanh across the interface) but uses it only to
    decide how much of each cell's volume crosses each face: the update is
    in flux form, so nothing has to be put back.

    Per sweep s (faces normal to one axis, see directionalSweeps):
      1. Reconstruction, in each interface cell (epsilon < alpha <
         1 - epsilon): the unit normal n = grad(alpha)/|grad(alpha)| in the
         cell's unit coordinates X in [0, 1]^D, grad(alpha) from the vertex
         values (volPointInterpolation, then face means and Gauss: Youngs'
         3x3(x3) stencil on a uniform mesh), and the planar profile
             H(X) = 1/2 [1 + tanh(beta (n . (X - 1/2) + d))],
         d such that the cell average of H is alpha (tanhProfile.H). Along
         an axis-aligned normal this is the 1-D THINC of METHODS.md section
         2 with x~ = 1/2 - d; for an oblique one it is the profile of
         Ii et al.'s MTHINC (2012, JCP 231:2328), not a 1-D tanh per
         direction, which is what keeps corners and oblique lines.
      2. Flux: through a face with flux phi_f, the upwind cell C (width h_s
         along s) sends the part of its profile in the slab of thickness
         c = |phi_f| deltaT/(|S_f| h_s) next to the face,
             F_f = integral of H over that slab (unit coordinates),
         clipped to [max(0, c - (1 - alpha_C)), min(alpha_C, c)] (no more
         water and no more air than C holds). Cells that are not interface
         cells (pure, or no gradient: a lone droplet cell) send alpha_C c,
         i.e. upwind. alphaPhi_f = sign(phi_f) F_f V_C/deltaT.
         A cell with outflow through both of its faces of the sweep (a
         diverging phi_s) could still send more water, or air, than it
         holds, as the slabs along a non-analytic direction have other
         quadrature points than the cell's integral that fixed d (without
         the limiter alpha reached -2e-10 in the dam break). Its outflows
         are then scaled down together to what it holds
         (CULtangentVofFluxes.C); each face keeps one flux.
      3. Update (Weymouth & Yue 2010, JCP 229:2853):
             alpha <- alpha - deltaT [div(alphaPhi_s) - c^n div(phi_s)],
         c^n = 1 where alpha >= 1/2 at the start of the step, the same in
         all sweeps; the sweep order alternates every step (x y z, z y x).

    Properties:
      - conservative: one flux per face, and the dilatation terms add up to
        c^n div(phi) over the sweeps, zero for a divergence-free phi
        (round-off with a stream-function flux, the pressure tolerance in
        a solver);
      - bounded: the clipping and the outflow limiter keep a cell from
        giving more than it has; what it receives is bounded by Weymouth &
        Yue's condition, face Courant number <= 1/2 per direction: keep
        maxAlphaCo <= 0.5. Observed: alpha within 3e-20 of [0, 1] in every
        bench-vof run (Courant 0.5) and in the dam break (printed Courant
        up to 0.63);
      - consistent: alphaPhi is the flux that changed alpha, so rhoPhi is
        the mass flux of the step;
      - sharp: 0.12 < alpha < 0.88 over 2/beta cell widths along the
        normal; with beta 8 the band 0.01 < alpha < 0.99 is 1.0-1.5 cells
        per cell of interface length.

    beta: larger is sharper. In bench-vof on 64^2, beta 3.5 (Xiao's 1-D
    value) gave 14 % (Zalesak) and 15 % (vortex) more E1 than beta 8;
    beta 20 gave 3 % more on Zalesak and 14 % less on the vortex (on 128^2:
    +2 % and -2 %). Three Gauss points instead of two changed E1 by < 2 %.
    epsilon only sets which cells count as pure: 1e-10 and 1e-3 gave the
    E1 of 1e-6 within 2 %.

    Needs a Cartesian (blockMesh box) mesh, like CUL. Processor and cyclic
    patches are followed (the upwind cell's profile is taken from across
    the patch); at other patches inflow takes the boundary value of alpha.

Usage
    \verbatim
    "alpha.water.*"
    {
        method    CULtangent;
        beta      8;          // sharpness of the tanh profile
        epsilon   1e-6;       // pure-cell tolerance
    }
    \endverbatim

    \table
        Property | Description                              | Type   | Required | Default
        beta     | tanh sharpness per cell width, 0 < beta < 1000 | scalar | no | 8
        epsilon  | reconstruct where epsilon < alpha < 1 - epsilon, 1e-12 < epsilon < 0.5 | scalar | no | 1e-6
    \endtable

SourceFiles
    CULtangentVof.C
    CULtangentVofFluxes.C
    tanhProfile.C

\*---------------------------------------------------------------------------*/

#ifndef CULtangentVof_H
#define CULtangentVof_H

#include "CULvof.H"
#include "tanhProfile.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class CULtangentVof
:
    public CULvof
{
    // Private Data

        scalar epsilon_;

        tanhProfile profile_;

        //- Cell widths along x, y, z (0 along an empty direction)
        volVectorField cellWidth_;

        //- Unit normal in cell coordinates (zero: not an interface cell)
        volVectorField normal_;

        //- Offset d of the profile
        volScalarField offset_;

        //- The faces of each cell that the gradient sums, those on empty
        //  patches left out (their area has no solved component), found
        //  once: reconstruct() runs every sweep
        labelListList gradFaces_;

        //- Scratch fields of a sweep (cell divergences, outflows), kept to
        //  save their allocation every sweep
        mutable scalarField divFlux_, divPhi_, waterOut_, airOut_;


    // Private Member Functions

        //- Patch types of the reconstruction fields: alpha1's coupled and
        //  empty ones, calculated elsewhere
        static wordList reconstructionPatchTypes(const volScalarField& alpha1);

        //- The cells' non-empty faces (gradFaces_)
        static labelListList nonEmptyCellFaces(const fvMesh& mesh);

        //- Normals and offsets from the current alpha
        void reconstruct();

        //- Cell divergences of flux and phiS (fvc::surfaceIntegrate's sums
        //  and order, both in one pass and without temporary fields)
        void divergences
        (
            const surfaceScalarField& flux,
            const surfaceScalarField& phiS
        ) const;

        //- Volume fraction F (of the upwind cell) through a face: the
        //  cell's alpha, normal and offset, the sweep axis s, whether the
        //  face is on the cell's + side along s, the slab thickness c
        scalar fluxFraction
        (
            const scalar alpha,
            const vector& n,
            const scalar d,
            const direction s,
            const bool plusSide,
            const scalar c
        ) const;

        //- alphaPhi of one sweep with flux phiS
        tmp<surfaceScalarField> sweepFlux(const surfaceScalarField& phiS) const;

        //- Scale a cell's outflows of the sweep down where together they
        //  would take more water (or air) than the cell holds
        void limitOutflow
        (
            const surfaceScalarField& phiS,
            surfaceScalarField& flux
        ) const;


public:

    TypeName("CULtangent");

    CULtangentVof
    (
        volScalarField& alpha1,
        const surfaceScalarField& phi,
        const volVectorField& U,
        const dictionary& dict
    );

    virtual ~CULtangentVof() = default;

    virtual void advect();

    virtual bool conservative() const
    {
        return true;
    }
};


} // End namespace Foam

#endif

// ************************************************************************* //
