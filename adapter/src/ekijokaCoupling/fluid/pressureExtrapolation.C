#include "pressureExtrapolation.H"
#include "inputError.H"
#include "Switch.H"

Foam::ekijoka::pressureExtrapolation::pressureExtrapolation
(
    volScalarField& p,
    const dictionary& pimpleDict,
    const bool byDefault
)
:
    p_(p)
{
    bool on = byDefault;
    const word key("pressureExtrapolation");
    if (pimpleDict.found(key))
    {
        const word value(pimpleDict.get<word>(key));
        const Switch sw(value, true);
        if (!sw.valid())
        {
            inputError
            (
                "system/fvSolution", "PIMPLE." + key,
                "'" + value + "' is not yes or no",
                key + " yes; (or no: the upstream solver's first guess)"
            );
        }
        on = sw;
    }
    if (!on) return;

    const fvMesh& mesh = p.mesh();
    previous_.reset
    (
        new volScalarField
        (
            IOobject
            (
                p.name() + "Prev",
                mesh.time().timeName(),
                mesh,
                IOobject::READ_IF_PRESENT,
                IOobject::AUTO_WRITE
            ),
            p
        )
    );
    Info<< "ekijoka: pressure: each step's first guess extrapolated from the "
        << "last two (PIMPLE pressureExtrapolation; " << previous_().name();
    if (previous_().headerOk())
    {
        Info<< " read from " << mesh.time().timeName() << ")" << endl;
    }
    else
    {
        Info<< " = " << p.name() << " at the start)" << endl;
    }
}


void Foam::ekijoka::pressureExtrapolation::predict(const Time& runTime)
{
    if (!active()) return;

    // the internal field only: the boundary values follow from the
    // corrector's constraints (fixedFluxPressure needs its gradient first)
    const scalarField current(p_.primitiveField());
    const scalar ratio = runTime.deltaTValue()/runTime.deltaT0Value();
    p_.primitiveFieldRef() += ratio*(current - previous_().primitiveField());
    previous_().primitiveFieldRef() = current;
}
