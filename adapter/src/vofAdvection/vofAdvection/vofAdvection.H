/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::vofAdvection

Description
    Advects a volume fraction alpha1 (water 1, air 0) over one time step
    with a given volumetric face flux phi, and returns the phase-1 volume
    flux alphaPhi and the mass flux rhoPhi that the momentum equation needs.
    The method is chosen per case in system/fvSolution, in the solver
    dictionary of alpha1 (the one interFoam reads):

    \verbatim
    solvers
    {
        "alpha.water.*"
        {
            method          CUL;      // MULES | isoAdvector | CUL | CULtangent
            nAlphaSubCycles 1;        // read by the solver, not by the method
            // ... the method's own keys (see its header)
        }
    }
    \endverbatim

    Methods (one class each, one folder each):
      - MULES       (MULESvof.H)      interFoam's alphaEqn.H: flux-corrected
                                      MULES with interface compression cAlpha
      - isoAdvector (isoAdvectorVof.H) OpenFOAM's own isoAdvection class, as
                                      interIsoFoam uses it (geometric)
      - CUL         (CULvof.H)        CULbounded (ULTIMATE-limited QUICKEST)
                                      in directional sweeps (Cartesian mesh)
      - CULtangent  (CULtangentVof.H) the tangent (tanh) family made
                                      conservative: THINC fluxes of a planar
                                      tanh profile in directional sweeps
                                      (Cartesian mesh)

    Without a `method` entry a solver keeps its stock alpha equation
    (selected() is false): interIbDemFoam is then interFoam step for step.

    Contract for every method:
      - advect() advances alpha1 from its current value over one
        mesh.time().deltaT() (a sub-cycle's step inside subCycle) and
        corrects alpha1's boundary conditions;
      - afterwards alphaPhi() is the phase-1 volume flux [m3/s] of that step
        (for the conservative methods exactly the flux whose divergence
        changed alpha1), and rhoPhi(rho1, rho2) = alphaPhi (rho1 - rho2)
        + phi rho2, as interFoam's alphaEqn.H forms it;
      - phi must be divergence-free (the solver's pressure equation).

    A misspelt method or key is one line (ekijoka: error: system/fvSolution:
    solvers.alpha.water.KEY: ...; fix: ...) and exit 1.

SourceFiles
    vofAdvection.C
    vofAdvectionNew.C

\*---------------------------------------------------------------------------*/

#ifndef vofAdvection_H
#define vofAdvection_H

#include "volFields.H"
#include "surfaceFields.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class vofAdvection Declaration
\*---------------------------------------------------------------------------*/

class vofAdvection
{
protected:

    // Protected Data

        const fvMesh& mesh_;

        //- The volume fraction, advanced in place
        volScalarField& alpha1_;

        //- Volumetric face flux (divergence-free)
        const surfaceScalarField& phi_;

        //- Cell velocity (isoAdvector interpolates it to the interface)
        const volVectorField& U_;

        //- The solver dictionary of alpha1 (fvSolution solvers.<alpha1>)
        const dictionary dict_;

        //- Phase-1 volume flux of the last advect() [m3/s]
        surfaceScalarField alphaPhi_;


    // Protected Member Functions

        //- Refuse keys that no method, MULES or the solver knows (typos)
        void checkKeys() const;

        //- "system/fvSolution", for messages
        static const char* fileName() { return "system/fvSolution"; }

        //- "solvers.<alpha1 name>.key", for messages
        string keyPath(const word& key) const;


public:

    //- Runtime type information
    TypeName("vofAdvection");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            vofAdvection,
            dictionary,
            (
                volScalarField& alpha1,
                const surfaceScalarField& phi,
                const volVectorField& U,
                const dictionary& dict
            ),
            (alpha1, phi, U, dict)
        );


    // Constructors

        vofAdvection
        (
            volScalarField& alpha1,
            const surfaceScalarField& phi,
            const volVectorField& U,
            const dictionary& dict
        );

        vofAdvection(const vofAdvection&) = delete;
        void operator=(const vofAdvection&) = delete;


    // Selectors

        //- Is a method named in the solver dictionary of alpha1?
        static bool selected(const volScalarField& alpha1);

        //- The method named by `method` (selected() must be true)
        static autoPtr<vofAdvection> New
        (
            volScalarField& alpha1,
            const surfaceScalarField& phi,
            const volVectorField& U
        );


    //- Destructor
    virtual ~vofAdvection() = default;


    // Member Functions

        //- Advance alpha1 over mesh.time().deltaT()
        virtual void advect() = 0;

        //- Does advect() keep sum(alpha1 V) up to the boundary fluxes?
        virtual bool conservative() const = 0;

        //- Phase-1 volume flux of the last advect()
        const surfaceScalarField& alphaPhi() const
        {
            return alphaPhi_;
        }

        //- Mass flux of the last advect(): alphaPhi (rho1 - rho2) + phi rho2
        tmp<surfaceScalarField> rhoPhi
        (
            const dimensionedScalar& rho1,
            const dimensionedScalar& rho2
        ) const;

        //- Phase-1 volume sum(alpha1 V) over all ranks
        scalar volume() const;

        //- Keys common to all methods (the solver's, MULES's limiter's)
        static const wordList& commonKeys();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
