#include "runGuards.H"
#include "IOdictionary.H"
#include "dictionaryChecks.H"
#include "globalIndex.H"
#include "OFstream.H"
#include "OSspecific.H"
#include <cmath>
#include <sstream>

namespace
{

bool isFiniteValue(const Foam::scalar s) { return std::isfinite(s); }
bool isFiniteValue(const Foam::vector& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

//- Whether every value of the field is finite (no branch per value)
bool allFinite(const Foam::scalarField& f)
{
    bool finite = true;
    for (const Foam::scalar s : f) finite &= std::isfinite(s);
    return finite;
}

bool allFinite(const Foam::vectorField& f)
{
    bool finite = true;
    for (const Foam::vector& v : f)
    {
        finite &= std::isfinite(v.x()) & std::isfinite(v.y()) & std::isfinite(v.z());
    }
    return finite;
}

//- The first non-empty string over the ranks, on every rank
Foam::string firstOverRanks(const Foam::string& local)
{
    using namespace Foam;
    List<string> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = local;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    for (const string& s : all)
    {
        if (!s.empty()) return s;
    }
    return string();
}

//- Copy the written fields of the mesh into copies. Every step keeps one:
//  the copies of the last step are overwritten in place (a memory copy),
//  and made anew only when the set of fields changes.
template<class Type>
void copyAll
(
    const Foam::fvMesh& mesh,
    Foam::PtrList<Type>& copies
)
{
    using namespace Foam;
    DynamicList<const Type*> fields;
    for (const word& name : mesh.sortedNames<Type>())
    {
        const Type& f = mesh.lookupObject<Type>(name);
        if (f.writeOpt() == IOobject::AUTO_WRITE) fields.append(&f);
    }
    bool same = (fields.size() == copies.size());
    for (label i = 0; same && i < fields.size(); ++i)
    {
        same = (copies[i].name() == fields[i]->name());
    }
    if (same)
    {
        forAll(fields, i)
        {
            copies[i] == *fields[i];    // internal and boundary values
        }
        return;
    }
    copies.clear();
    copies.setSize(fields.size());
    forAll(fields, i)
    {
        copies.set
        (
            i,
            new Type
            (
                IOobject
                (
                    fields[i]->name(), mesh.time().timeName(), mesh,
                    IOobject::NO_READ, IOobject::NO_WRITE, false
                ),
                *fields[i]
            )
        );
    }
}

//- Write a field into dir (regIOobject::write would move it to the current
//  time's directory)
template<class Type>
void writeInto(const Foam::PtrList<Type>& fields, const Foam::fileName& dir)
{
    using namespace Foam;
    for (const Type& f : fields)
    {
        OFstream os(dir/f.name(), f.time().writeFormat());
        f.writeHeader(os);
        f.writeData(os);
        IOobject::writeEndDivider(os);
    }
}

} // End anonymous namespace


Foam::ekijoka::runGuards::runGuards
(
    const fvMesh& mesh,
    const dictionary* dict,
    const fileName& dictFile,
    const vector& g,
    const scalar particleSpeed,
    const scalar restored
)
:
    mesh_(mesh),
    maxVelocity_(0),
    goodTime_(mesh.time().value()),
    goodIndex_(mesh.time().timeIndex()),
    goodDeltaT_(mesh.time().deltaTValue()),
    goodDeltaT0_(mesh.time().deltaT0Value())
{
    if (dict)
    {
        checkKeys(*dict, {"maxVelocity"}, dictFile);
        maxVelocity_ = readOptional<scalar>(*dict, "maxVelocity", 0, dictFile);
        if (dict->found("maxVelocity") && maxVelocity_ <= 0)
        {
            inputError
            (
                dictFile, "guards.maxVelocity",
                "must be a speed above 0 m/s, not " + Foam::name(maxVelocity_),
                "give the largest plausible speed in m/s, e.g. 'maxVelocity 20;'"
            );
        }
    }
    if (maxVelocity_ <= 0 && restored > 0)
    {
        maxVelocity_ = restored;
    }
    if (maxVelocity_ <= 0)
    {
        scalar U0 = particleSpeed;
        if (mesh.foundObject<volVectorField>("U"))
        {
            const volVectorField& U = mesh.lookupObject<volVectorField>("U");
            U0 = max(U0, gMax(mag(U.primitiveField())()));
            // one reduction for all patches: the ranks have different numbers
            // of processor patches (a reduction per patch hung 4 ranks)
            scalar patches = 0;
            for (const auto& pf : U.boundaryField())
            {
                if (pf.size()) patches = max(patches, max(mag(pf)()));
            }
            U0 = max(U0, returnReduce(patches, maxOp<scalar>()));
        }
        // and the mean speed a meanVelocityForce drives (a flow from rest)
        if (mesh.foundObject<IOdictionary>("fvOptions"))
        {
            for (const entry& e : mesh.lookupObject<IOdictionary>("fvOptions"))
            {
                if (e.isDict() && e.dict().found("Ubar"))
                {
                    U0 = max(U0, mag(e.dict().get<vector>("Ubar")));
                }
            }
        }
        const scalar L = mag(mesh.bounds().span());
        maxVelocity_ = 10*(Foam::sqrt(2*mag(g)*L) + U0);
    }
    Info<< "ekijoka: guards: stop at a non-finite field value or a speed above "
        << maxVelocity_ << " m/s" << endl;
}


Foam::string Foam::ekijoka::runGuards::describeCell(const point& p) const
{
    const label c = mesh_.findCell(p);
    // collective: on every rank, whether it holds the point or not
    const globalIndex cells(mesh_.nCells());
    string local;
    if (c >= 0)
    {
        local = "cell " + Foam::name(cells.toGlobal(c)) + " at "
          + Foam::name(mesh_.C()[c]);
    }
    return firstOverRanks(local);
}


Foam::string Foam::ekijoka::runGuards::checkFluid() const
{
    // Every step but the last is sound: one branch-free pass over each
    // field says so, and the cell is looked for only when a rank found a
    // fault. The fields checked are the written ones, the run's state (the
    // others, rho, mu, gh, the old times..., are made from them: a fault in
    // one is in the state by the next step); U's pass checks the speed
    // bound and finiteness at once (a NaN or an infinity fails the bound).
    bool sound = true;
    for (const word& name : mesh_.sortedNames<volScalarField>())
    {
        const volScalarField& f = mesh_.lookupObject<volScalarField>(name);
        if (f.writeOpt() != IOobject::AUTO_WRITE) continue;
        sound = sound && allFinite(f);
    }
    for (const word& name : mesh_.sortedNames<volVectorField>())
    {
        const volVectorField& f = mesh_.lookupObject<volVectorField>(name);
        if (name == "U" || f.writeOpt() != IOobject::AUTO_WRITE) continue;
        sound = sound && allFinite(f);
    }
    if (mesh_.foundObject<volVectorField>("U"))
    {
        const vectorField& U = mesh_.lookupObject<volVectorField>("U");
        const scalar bound2 = sqr(maxVelocity_);
        bool slow = true;
        for (const vector& u : U) slow &= (magSqr(u) <= bound2);
        sound = sound && slow;
    }
    if (returnReduce(sound, andOp<bool>())) return string();
    return describeFault();
}


Foam::string Foam::ekijoka::runGuards::describeFault() const
{
    const globalIndex cells(mesh_.nCells());
    auto where = [&](const label c)
    {
        return "cell " + Foam::name(cells.toGlobal(c)) + " at "
          + Foam::name(mesh_.C()[c]);
    };
    string local;
    for (const word& name : mesh_.sortedNames<volScalarField>())
    {
        const scalarField& f = mesh_.lookupObject<volScalarField>(name);
        forAll(f, c)
        {
            if (!isFiniteValue(f[c]))
            {
                local = name + " = " + Foam::name(f[c]) + " in " + where(c);
                break;
            }
        }
        if (!local.empty()) break;
    }
    if (local.empty())
    {
        for (const word& name : mesh_.sortedNames<volVectorField>())
        {
            const vectorField& f = mesh_.lookupObject<volVectorField>(name);
            forAll(f, c)
            {
                if (!isFiniteValue(f[c]))
                {
                    local = name + " = " + Foam::name(f[c]) + " in " + where(c);
                    break;
                }
            }
            if (!local.empty()) break;
        }
    }
    if (local.empty() && mesh_.foundObject<volVectorField>("U"))
    {
        const vectorField& U = mesh_.lookupObject<volVectorField>("U");
        forAll(U, c)
        {
            if (mag(U[c]) > maxVelocity_)
            {
                local = "|U| = " + Foam::name(mag(U[c])) + " m/s, above the bound "
                  + Foam::name(maxVelocity_) + " m/s (guards.maxVelocity), in "
                  + where(c);
                break;
            }
        }
    }
    return firstOverRanks(local);
}


void Foam::ekijoka::runGuards::keep()
{
    const Time& t = mesh_.time();
    goodTime_ = t.value();
    goodIndex_ = t.timeIndex();
    goodDeltaT_ = t.deltaTValue();
    goodDeltaT0_ = t.deltaT0Value();
    copyAll(mesh_, scalars_);
    copyAll(mesh_, vectors_);
    copyAll(mesh_, fluxes_);
}


Foam::word Foam::ekijoka::runGuards::goodTimeName() const
{
    return mesh_.time().timeName(goodTime_);
}


void Foam::ekijoka::runGuards::writeGood() const
{
    const fileName timeDir = mesh_.time().path()/goodTimeName();
    mkDir(timeDir/"uniform");
    writeInto(scalars_, timeDir);
    writeInto(vectors_, timeDir);
    writeInto(fluxes_, timeDir);

    // What Time writes at a write time, so that startFrom latestTime
    // resumes with the step index (and the step) of the good state
    OFstream os(timeDir/"uniform"/"time");
    os.precision(17);
    os  << "FoamFile { version 2.0; format ascii; class dictionary; "
        << "location \"" << goodTimeName() << "/uniform\"; object time; }\n"
        << "value " << goodTime_ << ";\nname \"" << goodTimeName() << "\";\n"
        << "index " << goodIndex_ << ";\ndeltaT " << goodDeltaT_
        << ";\ndeltaT0 " << goodDeltaT0_ << ";\n";
}
