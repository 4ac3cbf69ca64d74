/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "isoAdvectorVof.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(isoAdvectorVof, 0);
    addToRunTimeSelectionTable(vofAdvection, isoAdvectorVof, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::isoAdvectorVof::isoAdvectorVof
(
    volScalarField& alpha1,
    const surfaceScalarField& phi,
    const volVectorField& U,
    const dictionary& dict
)
:
    vofAdvection(alpha1, phi, U, dict),
    advector_(alpha1, phi, U)
{
    checkKeys();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::isoAdvectorVof::advect()
{
    advector_.advect();

    // dVf/deltaT: the phase-1 volume flux of this step
    alphaPhi_ = advector_.getRhoPhi
    (
        dimensionedScalar("one", dimless, 1.0),
        dimensionedScalar(dimless, Zero)
    );
}


// ************************************************************************* //
