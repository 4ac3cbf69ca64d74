#include "sceneProperties.H"
#include "dictionaryChecks.H"
#include "liggghtsDriver.H"
#include "IOdictionary.H"
#include "fvMesh.H"
#include "volFields.H"
#include "uniformDimensionedFields.H"

namespace
{

//- One of a list of words, or a one-line error listing the valid ones
Foam::label choose
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::wordList& valid,
    const Foam::fileName& file
)
{
    using namespace Foam;
    const word value = ekijoka::readRequired<word>
    (
        dict, key, file, key + " " + valid.last() + ";"
    );
    const label i = valid.find(value);
    if (i < 0)
    {
        string list;
        for (const word& w : valid) list += " " + w;
        ekijoka::inputError
        (
            file, key, "unknown value '" + value + "'",
            "valid values are:" + list
        );
    }
    return i;
}


//- An optional case dictionary (constant/<name>), read on every rank
Foam::autoPtr<Foam::IOdictionary> readIfPresent
(
    const Foam::Time& runTime,
    const Foam::word& name
)
{
    using namespace Foam;
    IOobject io
    (
        name, runTime.constant(), runTime,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (!io.typeHeaderOk<IOdictionary>(false)) return nullptr;
    return autoPtr<IOdictionary>(new IOdictionary(io));
}

} // End anonymous namespace


Foam::ekijoka::sceneProperties::sceneProperties
(
    const Time& runTime,
    const word& solver
)
:
    runTime_(runTime),
    dictFile_("constant/sceneProperties"),
    declared_(false),
    fluid_(noFluid),
    particles_(false),
    ib_(false),
    surfaceTension_(false),
    g_(Zero)
{
    autoPtr<IOdictionary> dict = readIfPresent(runTime, "sceneProperties");
    if (dict.valid())
    {
        declared_ = true;
        read(dict());
    }
    else
    {
        infer(solver);
    }
    checkSolver(solver);
    checkFiles();
}


Foam::word Foam::ekijoka::sceneProperties::fluidName(const fluidType f)
{
    static const char* names[] = {"none", "singlePhase", "waterAir"};
    return names[f];
}


Foam::word Foam::ekijoka::sceneProperties::application(const fluidType f)
{
    static const char* apps[] = {"demFoam", "pimpleIbDemFoam", "interIbDemFoam"};
    return apps[f];
}


void Foam::ekijoka::sceneProperties::refuse
(
    const word& key,
    const string& problem,
    const string& fix
) const
{
    inputError(dictFile_, key, problem, fix);
}


void Foam::ekijoka::sceneProperties::read(const dictionary& dict)
{
    checkKeys
    (
        dict, {"fluid", "particles", "coupling", "surfaceTension", "gravity"},
        dictFile_
    );
    fluid_ = fluidType
    (
        choose(dict, "fluid", {"none", "singlePhase", "waterAir"}, dictFile_)
    );
    particles_ = choose(dict, "particles", {"none", "DEM"}, dictFile_) == 1;
    ib_ = choose(dict, "coupling", {"none", "immersedBoundary"}, dictFile_) == 1;
    g_ = readRequired<vector>(dict, "gravity", dictFile_, "gravity (0 -9.81 0);");

    if (fluid_ == waterAir)
    {
        surfaceTension_ = readRequired<Switch>
        (
            dict, "surfaceTension", dictFile_, "surfaceTension off;"
        );
    }
    else if (dict.found("surfaceTension"))
    {
        refuse
        (
            "surfaceTension", "only a waterAir fluid has an interface (fluid is "
          + fluidName(fluid_) + ")",
            "remove surfaceTension, or set fluid waterAir"
        );
    }

    if (fluid_ == noFluid && !particles_)
    {
        refuse
        (
            "fluid", "fluid none and particles none: nothing to simulate",
            "declare a fluid (singlePhase, waterAir) or particles DEM"
        );
    }
    if (ib_ && !particles_)
    {
        refuse
        (
            "coupling", "immersedBoundary needs particles (particles is none)",
            "set particles DEM, or coupling none"
        );
    }
    if (ib_ && fluid_ == noFluid)
    {
        refuse
        (
            "coupling", "immersedBoundary needs a fluid (fluid is none)",
            "set fluid singlePhase or waterAir, or coupling none"
        );
    }
}


void Foam::ekijoka::sceneProperties::infer(const word& solver)
{
    // The scene the solver did before sceneProperties existed
    fluid_ =
        solver == application(waterAir) ? waterAir
      : solver == application(singlePhase) ? singlePhase
      : noFluid;
    autoPtr<IOdictionary> dem = readIfPresent(runTime_, "demProperties");
    particles_ = dem.valid() || fluid_ == noFluid;
    ib_ = dem.valid() && fluid_ != noFluid && dem->found("immersedBoundary");
    surfaceTension_ = fluid_ == waterAir;
    IOobject gIo
    (
        "g", runTime_.constant(), runTime_,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (gIo.typeHeaderOk<uniformDimensionedVectorField>(true))
    {
        g_ = uniformDimensionedVectorField(gIo).value();
    }
}


void Foam::ekijoka::sceneProperties::checkSolver(const word& solver) const
{
    if (solver == application(fluid_)) return;
    refuse
    (
        "fluid", solver + " cannot simulate fluid " + fluidName(fluid_),
        "run " + application(fluid_) + " for this scene (or change fluid)"
    );
}


void Foam::ekijoka::sceneProperties::checkFiles() const
{
    if (!declared_) return;
    const bool hasDem = readIfPresent(runTime_, "demProperties").valid();
    if (particles_ && !hasDem)
    {
        refuse
        (
            "particles", "particles DEM but there is no constant/demProperties",
            "write constant/demProperties with deck \"DEM/in.liggghts\"; "
            "or set particles none"
        );
    }
    if (!particles_ && hasDem)
    {
        refuse
        (
            "particles", "particles none but constant/demProperties exists "
            "(it would be ignored)",
            "set particles DEM, or remove constant/demProperties"
        );
    }
}


void Foam::ekijoka::sceneProperties::checkFluid(const fvMesh& mesh) const
{
    if (!declared_) return;
    const Time& runTime = mesh.time();

    if (fluid_ == waterAir)
    {
        IOobject alpha
        (
            "alpha.water", runTime.timeName(), mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
        if (!alpha.typeHeaderOk<volScalarField>(false))
        {
            refuse
            (
                "fluid", "waterAir needs the volume fraction " + runTime.timeName()
              + "/alpha.water, which is missing",
                "write " + runTime.timeName() + "/alpha.water (setFields), or "
                "set fluid singlePhase for one fluid"
            );
        }

        // surfaceTension against sigma: a plain or dimensioned scalar, or
        // a surfaceTensionModel dictionary (taken as on unless constant 0)
        const IOdictionary transport
        (
            IOobject
            (
                "transportProperties", runTime.constant(), mesh,
                IOobject::MUST_READ, IOobject::NO_WRITE, false
            )
        );
        scalar sigma = 1;
        if (transport.isDict("sigma"))
        {
            const dictionary& s = transport.subDict("sigma");
            if (s.getOrDefault<word>("type", "constant") == "constant")
            {
                sigma = s.get<scalar>("sigma");
            }
        }
        else
        {
            // "sigma 0.07;" or "sigma [1 0 -2 0 0 0 0] 0.07;": the last number
            ITstream& is = transport.lookup("sigma");
            for (const token& t : is)
            {
                if (t.isNumber()) sigma = t.number();
            }
        }
        if (surfaceTension_ != (sigma > 0))
        {
            refuse
            (
                "surfaceTension",
                string(surfaceTension_ ? "on" : "off")
              + " but sigma in constant/transportProperties is "
              + Foam::name(sigma),
                surfaceTension_
                  ? string("set sigma > 0 (water-air: 0.07), or surfaceTension off")
                  : string("set sigma 0, or surfaceTension on")
            );
        }
    }

    IOobject gIo
    (
        "g", runTime.constant(), mesh,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (!gIo.typeHeaderOk<uniformDimensionedVectorField>(true))
    {
        if (fluid_ == waterAir)
        {
            refuse
            (
                "gravity", "waterAir reads gravity from constant/g, which is missing",
                "write constant/g with value " + Foam::name(g_)
            );
        }
        return;
    }
    const vector g = uniformDimensionedVectorField(gIo).value();
    if (mag(g - g_) > 1e-9*max(mag(g_), 1.0))
    {
        refuse
        (
            "gravity", Foam::name(g_) + " but constant/g is " + Foam::name(g),
            "make constant/g and gravity the same"
        );
    }
}


void Foam::ekijoka::sceneProperties::checkDeckGravity
(
    const liggghtsDriver& dem,
    const fileName& deck
) const
{
    const vector g = dem.gravity();
    if (mag(g - g_) <= 1e-9*max(mag(g_), 1.0)) return;
    if (!declared_)
    {
        // Inferred scenes take the fluid's gravity; the deck may differ
        // (as before the declaration): say so, refuse nothing
        Info<< "ekijoka: note: the deck's gravity " << g << " is not the"
            << " fluid's " << g_ << endl;
        return;
    }
    inputError
    (
        dictFile_, "gravity",
        Foam::name(g_) + " but the deck " + deck.name() + " has gravity "
      + Foam::name(g) + " (sum of its fix gravity)",
        "make the deck's 'fix ... gravity' and gravity the same"
    );
}


void Foam::ekijoka::sceneProperties::print(Ostream& os) const
{
    os  << "ekijoka: scene" << (declared_ ? "" : " (inferred: no constant/sceneProperties)")
        << ": fluid " << fluidName(fluid_)
        << ", particles " << (particles_ ? "DEM" : "none")
        << ", coupling " << (ib_ ? "immersedBoundary" : "none");
    if (fluid_ == waterAir)
    {
        os  << ", surfaceTension " << (surfaceTension_ ? "on" : "off");
    }
    os  << ", gravity " << g_ << " (application " << application(fluid_) << ")"
        << endl;
}
