//- fvSolution advection { directionalSplitting; timeIntegration; }, unknown keys refused

const dictionary& advectionDict = mesh.solutionDict().subOrEmptyDict("advection");
{
    const wordList validKeys({"directionalSplitting", "timeIntegration"});
    for (const entry& e : advectionDict)
    {
        if (!validKeys.found(e.keyword()))
        {
            FatalIOErrorInFunction(advectionDict)
                << "advection: " << e.keyword() << ": unknown key; fix: check the"
                << " spelling; valid keys are: " << validKeys << exit(FatalIOError);
        }
    }
}

const Switch directionalSplitting
(
    advectionDict.getOrDefault<Switch>("directionalSplitting", true)
);
const word timeIntegration
(
    advectionDict.getOrDefault<word>("timeIntegration", "Euler")
);
if (timeIntegration != "Euler" && timeIntegration != "RK3")
{
    FatalIOErrorInFunction(advectionDict)
        << "advection: timeIntegration: unknown method '" << timeIntegration
        << "'; fix: use one of: Euler RK3" << exit(FatalIOError);
}

// CUL integrates over deltaT itself: Runge-Kutta stages would apply it thrice
bool culScheme = false;
{
    for (const token& tok : mesh.divScheme("div(phi,T)"))
    {
        if (tok.isWord() && tok.wordToken().starts_with("CUL"))
        {
            culScheme = true;
            // Say what to do before OpenFOAM's "Unknown discretisation type"
            if
            (
                !surfaceInterpolationScheme<scalar>::MeshFluxConstructorTablePtr_
              || !surfaceInterpolationScheme<scalar>::MeshFluxConstructorTablePtr_
                    ->found(tok.wordToken())
            )
            {
                FatalErrorInFunction
                    << "system/fvSchemes: div(phi,T): scheme " << tok.wordToken()
                    << " is not loaded; fix: add libs (\"libculSchemes.so\"); to"
                    << " system/controlDict" << exit(FatalError);
            }
        }
    }
}
if (culScheme && timeIntegration != "Euler")
{
    FatalIOErrorInFunction(advectionDict)
        << "advection: timeIntegration: " << timeIntegration << " with the CUL"
        << " scheme (div(phi,T)); fix: use Euler, CUL already integrates over deltaT"
        << exit(FatalIOError);
}

Info<< "culAdvectionFoam: directionalSplitting " << directionalSplitting
    << ", timeIntegration " << timeIntegration
    << ", div(phi,T) " << mesh.divScheme("div(phi,T)").toString() << nl << endl;
