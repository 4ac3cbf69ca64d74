/*---------------------------------------------------------------------------*\
    Ekijoka: CUL advection scheme
    SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::CUL

Description
    Cubic-Lagrange semi-Lagrangian (CUL) advection in flux form: Leonard's
    QUICKEST (CMAME 19:59, 1979), a face interpolation scheme whose face value
    depends on the face Courant number c. With C the upwind cell, D the
    downwind cell and d = x_D - x_C:

        phi_f = phi_C + (1 - c)(1 - 2c)/6 (phi_D - phi_C)
                      + (1 - c^2)/3  d & grad(phi)_C

        c     = deltaT |F_f| nonOrthDeltaCoeff_f / |S_f|

    On a uniform 1-D mesh with a central (Gauss linear) gradient, the update
    T^{n+1} = T^n - deltaT fvc::div(phi, T) is exactly the semi-Lagrangian
    step that interpolates T at the departure point x_i - u deltaT with the
    cubic through the cells i-2 .. i+1 (u > 0) or i-1 .. i+2 (u < 0): third
    order in space and time, stable for c <= 1. For a mass flux (dimensions
    of rho*U*area, e.g. rhoPhi) the Courant number uses F_f/rho_f with the
    field "rho" interpolated linearly, as CoBlended does.

    The scheme is explicit: the c-dependent terms assume a forward-Euler step
    of length mesh.time().deltaT() with this very flux. Use it in fvc::div in
    an explicit update (culAdvectionFoam, or an explicit advection sub-step),
    not in an implicit fvm::div, and not with Runge-Kutta stages. Summing the
    1-D face operators in 2-D/3-D without cross terms is unstable for oblique
    flow (growth 1.28 per step for c_x = c_y = 0.5): apply it in directional
    sweeps, as culAdvectionFoam does on Cartesian meshes.

    CULbounded adds Leonard's ULTIMATE limiter (CMAME 88:17, 1991) for
    volume fractions. In normalised variables
    phi~ = (phi - phi_U)/(phi_D - phi_U), with the virtual far-upwind value
    phi_U = phi_D - 2 d & grad(phi)_C (exact in 1-D), the face value is
    clipped to [phi~_C, min(1, phi~_C/c)] where 0 < phi~_C < 1, and is the
    upwind value elsewhere, so the explicit 1-D update creates no new
    extrema (tests: a step profile stays in [0, 1] to round-off, also in
    2-D sweeps). For non-scalar types each component is limited on its own.

    On coupled patches (processor, cyclic) the neighbour cell's value and
    gradient come from patchNeighbourField(), so the face value is the same
    on both sides. Non-coupled boundary faces keep the boundary value.

Usage
    In system/controlDict:
    \verbatim
    libs ("libculSchemes.so");
    \endverbatim

    In system/fvSchemes:
    \verbatim
    divSchemes
    {
        div(phi,T)      Gauss CUL;                 // cell gradient: Gauss linear
        div(phi,alpha)  Gauss CULbounded;          // ULTIMATE-limited
        div(phi,s)      Gauss CUL grad(s);         // gradient from gradSchemes
    }
    \endverbatim

    Property (tokens after the scheme name):
    \table
        Property  | Description                        | Type | Required | Default
        gradient  | name of a gradSchemes entry for the cell gradient | word | no | Gauss linear, built in
    \endtable

    Anything but a central gradient (limited gradients, least squares on
    skewed meshes) lowers the order. A mass flux needs a volScalarField
    "rho" in the registry.

SourceFiles
    CUL.C

\*---------------------------------------------------------------------------*/

#ifndef CUL_H
#define CUL_H

#include "upwind.H"
#include "fvMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                             Class CUL Declaration
\*---------------------------------------------------------------------------*/

template<class Type>
class CUL
:
    public upwind<Type>
{
    // Private Data

        //- gradSchemes entry for the cell gradient; empty: Gauss linear
        word gradSchemeName_;

        //- Apply the ULTIMATE limiter
        const bool bounded_;


    // Private Member Functions

        //- Face Courant number of the flux this scheme was built with
        tmp<surfaceScalarField> faceCourant() const;

        //- Cell gradient of one component
        tmp<volVectorField> gradient(const volScalarField& vf) const;

        //- phi_f - phi_C for one component on the internal and coupled faces
        void componentCorrection
        (
            const volScalarField& vf,
            const surfaceScalarField& Co,
            surfaceScalarField& corr
        ) const;

        //- No copy construct
        CUL(const CUL&) = delete;

        //- No copy assignment
        void operator=(const CUL&) = delete;


protected:

        //- Construct from faceFlux and Istream, choosing the limiter
        CUL
        (
            const fvMesh& mesh,
            const surfaceScalarField& faceFlux,
            Istream& schemeData,
            const bool bounded
        );


public:

    //- Runtime type information
    TypeName("CUL");


    // Constructors

        //- Construct from Istream (the flux name is read from it)
        CUL(const fvMesh& mesh, Istream& schemeData);

        //- Construct from faceFlux and Istream
        CUL
        (
            const fvMesh& mesh,
            const surfaceScalarField& faceFlux,
            Istream& schemeData
        );


    // Member Functions

        //- The face value is upwind plus an explicit correction
        virtual bool corrected() const
        {
            return true;
        }

        //- phi_f - phi_C (upwind weights come from upwind<Type>)
        virtual tmp<GeometricField<Type, fvsPatchField, surfaceMesh>>
        correction(const GeometricField<Type, fvPatchField, volMesh>&) const;
};


/*---------------------------------------------------------------------------*\
                          Class CULbounded Declaration
\*---------------------------------------------------------------------------*/

//- CUL with the ULTIMATE limiter (see CUL)
template<class Type>
class CULbounded
:
    public CUL<Type>
{
public:

    //- Runtime type information
    TypeName("CULbounded");


    // Constructors

        //- Construct from Istream (the flux name is read from it)
        CULbounded(const fvMesh& mesh, Istream& schemeData)
        :
            CUL<Type>
            (
                mesh,
                mesh.lookupObject<surfaceScalarField>(word(schemeData)),
                schemeData,
                true
            )
        {}

        //- Construct from faceFlux and Istream
        CULbounded
        (
            const fvMesh& mesh,
            const surfaceScalarField& faceFlux,
            Istream& schemeData
        )
        :
            CUL<Type>(mesh, faceFlux, schemeData, true)
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
