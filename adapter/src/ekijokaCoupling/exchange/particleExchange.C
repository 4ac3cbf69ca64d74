#include "particleExchange.H"
#include "inputError.H"
#include "stepTimes.H"

namespace Foam
{
namespace ekijoka
{
    defineTypeNameAndDebug(particleExchange, 0);
    defineRunTimeSelectionTable(particleExchange, driver);
}
}


Foam::autoPtr<Foam::ekijoka::particleExchange>
Foam::ekijoka::particleExchange::New
(
    const word& name,
    liggghtsDriver& dem,
    const fvMesh& mesh,
    const fileName& dictFile
)
{
    auto cstrIter = driverConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        OStringStream valid;
        for (const word& w : driverConstructorTablePtr_->sortedToc())
        {
            valid << ' ' << w;
        }
        inputError
        (
            dictFile, "exchange", "unknown exchange '" + name + "'",
            "use one of:" + valid.str()
        );
    }
    return autoPtr<particleExchange>(cstrIter()(dem, mesh));
}


void Foam::ekijoka::particleExchange::sumShares
(
    const particleCloud& cloud,
    scalarField& values
) const
{
    if (!Pstream::parRun()) return;
    // the same particles in the same order on every rank: a sum by index
    Pstream::listCombineGather(values, plusEqOp<scalar>());
    Pstream::listCombineScatter(values);
    couplingTraffic::add(2*sizeof(scalar)*values.size());
}
