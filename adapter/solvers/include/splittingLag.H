/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::splittingLag

Description
    The momentum a PISO step's last corrector leaves out, given back to the
    liquid in the next step (Ekijoka; PIMPLE { splittingLag return; }).

    PISO's final velocity U_K solves A U_K = H(U_(K-1)) - grad p + f: the
    neighbours' share H is that of the velocity before the last corrector.
    Summed over the mesh, A U - H(U) telescopes to the change of momentum and
    the boundary fluxes; A U_K - H(U_(K-1)) does not, and the difference,
    E = H(U_K) - H(U_(K-1)), is momentum the liquid gains that neither the
    pressure nor the forcing gave it. Without an immersed boundary it is
    small (the last corrector changes U little). With one it is not: each
    corrector sets the forcing cells to their targets, and in the 2D seepage
    bed E summed over the mesh is about 1 % of the bed's buoyant weight, its
    sign changing with the number of correctors (-0.8 % with 2, +1.4 % with
    3), and the liquid's pressure drop against the grains' loads moves with
    it (docs/validation.md, upward seepage).

    With `return`, E of each step is added to every corrector's HbyA of the
    next one (HbyA += rAU E: a momentum source of the next step), so that
    over the steps the liquid gets from the forcing what the particles give
    back, whatever the number of correctors. Only with the immersed boundary
    on; E is written with the fields (ibSplittingLag) so that a restart goes
    on with it.

Usage
    system/fvSolution:
    \verbatim
    PIMPLE
    {
        splittingLag    return;     // default: ignore (interFoam's PISO)
    }
    \endverbatim
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_splittingLag_H
#define ekijoka_splittingLag_H

#include "fvCFD.H"
#include "inputError.H"

namespace Foam
{
namespace ekijoka
{

class splittingLag
{
    const bool on_;
    autoPtr<volVectorField> lag_;       //!< E of the last finished step
    autoPtr<volVectorField> given_;     //!< what this step gives back
    tmp<volVectorField> hStart_;        //!< H at the final corrector's start

    static bool read(const dictionary& pimpleDict)
    {
        const word mode(pimpleDict.getOrDefault<word>("splittingLag", "ignore"));
        if (mode != "ignore" && mode != "return")
        {
            inputError
            (
                "system/fvSolution", "PIMPLE.splittingLag",
                "unknown value '" + mode + "'",
                "use ignore (interFoam's and pimpleFoam's PISO) or return"
                " (the last corrector's splitting momentum given back next step)"
            );
        }
        return mode == "return";
    }

public:

    //- From the PIMPLE dictionary; on only with the immersed boundary.
    //  dims: those of the momentum equation's H (per volume); E is read
    //  here, at the start time, on a restart
    splittingLag
    (
        const fvMesh& mesh,
        const dictionary& pimpleDict,
        bool ib,
        const dimensionSet& dims
    )
    :
        on_(read(pimpleDict) && ib)
    {
        if (on_)
        {
            lag_.reset
            (
                new volVectorField
                (
                    IOobject
                    (
                        "ibSplittingLag", mesh.time().timeName(), mesh,
                        IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
                    ),
                    mesh,
                    dimensioned<vector>(dims, Zero)
                )
            );
            given_.reset(new volVectorField("ibSplittingLagGiven", lag_()));
            Info<< "ekijoka: PIMPLE splittingLag return: the last corrector's"
                << " splitting momentum goes back to the liquid next step"
                << endl;
        }
    }

    bool on() const { return on_; }

    //- After HbyA = rAU H(U) in a corrector (before the IB's forcing, which
    //  refreshes HbyA's coupled patches): HbyA += rAU E of the last step; on
    //  the final corrector it also keeps H(U) of its start
    void addTo
    (
        volVectorField& HbyA,
        const volScalarField& rAU,
        const fvVectorMatrix& UEqn,
        const bool firstCorrector,
        const bool finalCorrector
    )
    {
        if (!on_) return;
        if (firstCorrector) given_() = lag_();
        HbyA.primitiveFieldRef() += rAU.primitiveField()*given_().primitiveField();
        if (finalCorrector) hStart_ = UEqn.H();
    }

    //- After the final corrector's velocity (the IB's targets set):
    //  E = H(U_K) - H(U_(K-1))
    void update(const fvVectorMatrix& UEqn)
    {
        if (!on_ || !hStart_.valid()) return;
        lag_().primitiveFieldRef() =
            UEqn.H()().primitiveField() - hStart_().primitiveField();
        hStart_.clear();
    }
};

} // End namespace ekijoka
} // End namespace Foam

#endif
