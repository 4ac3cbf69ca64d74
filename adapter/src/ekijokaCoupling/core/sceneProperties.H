/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::sceneProperties

Description
    The scene's effects, declared in constant/sceneProperties: which fluid,
    whether there are grains, whether they are coupled to the fluid, surface
    tension and gravity. A run creates and solves only what is declared:

      fluid none         demFoam: LIGGGHTS alone, no mesh, no fluid fields
      fluid singlePhase  pimpleIbDemFoam: pimpleFoam, no volume fraction
      fluid waterAir     interIbDemFoam: interFoam (VoF)
      particles none     LIGGGHTS is not opened
      particles DEM      LIGGGHTS runs the deck of constant/demProperties
      coupling none      grains and fluid side by side (no exchange of loads
                         through the flow; prescribedLoad still applies)
      coupling immersedBoundary  resolved grains in the flow (the
                         immersedBoundary sub-dictionary of demProperties,
                         or its defaults when there is none)

    The declaration is checked against the files the tools read, so that a
    scene never says one thing while the inputs do another: the solver must
    be the one for the fluid; particles DEM needs constant/demProperties and
    particles none refuses one; waterAir needs alpha.water; surfaceTension
    must agree with sigma in transportProperties; gravity must agree with
    constant/g (when present) and with the sum of the deck's fix gravity.
    Every refusal is one line with the fix (inputError) and exit 1.

    Without constant/sceneProperties the scene is inferred from the solver
    and the files (as before the declaration existed) and printed, so that
    stock OpenFOAM cases run unchanged.

Usage
    constant/sceneProperties:
    \verbatim
    fluid           waterAir;           // none | singlePhase | waterAir
    particles       DEM;                // none | DEM
    coupling        immersedBoundary;   // none | immersedBoundary
    surfaceTension  off;                // on | off (waterAir only)
    gravity         (0 -9.81 0);        // m/s^2
    \endverbatim

    | key            | meaning                         | type   | required | default |
    |----------------|---------------------------------|--------|----------|---------|
    | fluid          | none, singlePhase or waterAir   | word   | yes      |         |
    | particles      | none or DEM                     | word   | yes      |         |
    | coupling       | none or immersedBoundary        | word   | yes      |         |
    | surfaceTension | interface tension (sigma > 0)   | switch | with waterAir | (refused otherwise) |
    | gravity        | gravitational acceleration      | vector | yes      |         |

    Gravity (0 0 0) is a scene without gravity (then constant/g and the
    deck must have none either).

SourceFiles
    sceneProperties.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_sceneProperties_H
#define ekijoka_sceneProperties_H

#include "Time.H"
#include "vector.H"

namespace Foam
{
class fvMesh;

namespace ekijoka
{

class liggghtsDriver;

class sceneProperties
{
public:

    enum fluidType { noFluid, singlePhase, waterAir };

private:

    // Private data

        const Time& runTime_;
        const fileName dictFile_;
        bool declared_;        //!< constant/sceneProperties exists
        fluidType fluid_;
        bool particles_;
        bool ib_;
        bool surfaceTension_;
        vector g_;


    // Private member functions

        void read(const dictionary& dict);

        //- Without constant/sceneProperties: what the files say
        void infer(const word& solver);

        //- The declaration against the solver and the case's files
        void checkSolver(const word& solver) const;
        void checkFiles() const;

        //- A problem with the declaration: names the key and the fix
        [[noreturn]] void refuse
        (
            const word& key, const string& problem, const string& fix
        ) const;

public:

    //- Read (or infer) and check the scene for this solver
    //  (demFoam, pimpleIbDemFoam or interIbDemFoam)
    sceneProperties(const Time& runTime, const word& solver);


    // Member functions

        static word fluidName(const fluidType f);

        //- The application that simulates a fluid type
        static word application(const fluidType f);

        fluidType fluid() const { return fluid_; }
        bool particles() const { return particles_; }
        bool immersedBoundary() const { return ib_; }
        bool surfaceTension() const { return surfaceTension_; }
        const vector& g() const { return g_; }
        const fileName& dictFile() const { return dictFile_; }

        //- Checks that need the mesh (fields in the start time, constant/g,
        //  sigma): call before the fields are created
        void checkFluid(const fvMesh& mesh) const;

        //- The deck's gravity (sum of its fix gravity) must be the scene's
        void checkDeckGravity(const liggghtsDriver& dem, const fileName& deck) const;

        //- "ekijoka: scene: ..." (the active effects)
        void print(Ostream& os) const;
};

} // End namespace ekijoka
} // End namespace Foam

#endif
