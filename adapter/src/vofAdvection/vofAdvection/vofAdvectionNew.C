/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "vofAdvection.H"
#include "inputError.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

bool Foam::vofAdvection::selected(const volScalarField& alpha1)
{
    return alpha1.mesh().solverDict(alpha1.name()).found("method");
}


Foam::autoPtr<Foam::vofAdvection> Foam::vofAdvection::New
(
    volScalarField& alpha1,
    const surfaceScalarField& phi,
    const volVectorField& U
)
{
    const dictionary& dict = alpha1.mesh().solverDict(alpha1.name());
    const string key("solvers." + alpha1.name() + ".method");

    word method;
    if (!dict.readIfPresent("method", method))
    {
        ekijoka::inputError
        (
            "system/fvSolution", key, "missing",
            "add method MULES; (or isoAdvector, CUL, CULtangent)"
        );
    }

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(method);
    if (!cstrIter.found())
    {
        OStringStream list;
        for (const word& w : dictionaryConstructorTablePtr_->sortedToc())
        {
            list << ' ' << w;
        }
        ekijoka::inputError
        (
            "system/fvSolution", key, "unknown method '" + method + "'",
            "use one of:" + list.str()
        );
    }

    Info<< "vofAdvection: " << alpha1.name() << " advected by " << method
        << endl;

    return cstrIter()(alpha1, phi, U, dict);
}


// ************************************************************************* //
