#include "loadModel.H"
#include "dictionaryChecks.H"


Foam::autoPtr<Foam::ekijoka::loadModel> Foam::ekijoka::loadModel::New
(
    const dictionary& dict,
    const fileName& dictFile,
    const particleStencils& stencils,
    const solidFraction& solid,
    const directForcing& forcing
)
{
    const word name = readOptional<word>(dict, "force", "momentumExchange", dictFile);
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        OStringStream valid;
        for (const word& w : dictionaryConstructorTablePtr_->sortedToc())
        {
            valid << ' ' << w;
        }
        inputError
        (
            dictFile, "immersedBoundary.force", "unknown force method '" + name + "'",
            "use one of:" + valid.str()
        );
    }
    return autoPtr<loadModel>(cstrIter()(dict, dictFile, stencils, solid, forcing));
}
