#include "frameAcceleration.H"
#include "inputError.H"
#include "IFstream.H"
#include "IOdictionary.H"
#include "Tuple2.H"
#include "interpolateSplineXY.H"

Foam::ekijoka::frameAcceleration::frameAcceleration(const fvMesh& mesh)
{
    // where fv::options looks: constant/ first, then system/
    const Time& runTime = mesh.time();
    const fileName dirs[] = {runTime.constant(), runTime.system()};
    for (const fileName& dir : dirs)
    {
        IOobject io
        (
            "fvOptions", dir, mesh,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
        if (!io.typeHeaderOk<IOdictionary>(true)) continue;

        dictFile_ = dir/"fvOptions";
        const IOdictionary options(io);
        for (const entry& e : options)
        {
            if (!e.isDict()) continue;
            const dictionary& d = e.dict();
            if (d.lookupOrDefault<word>("type", "") != "tabulatedAccelerationSource")
            {
                continue;
            }
            if (!d.lookupOrDefault<Switch>("active", true)) continue;
            if (active())
            {
                inputError
                (
                    dictFile_, e.keyword(),
                    "a second tabulatedAccelerationSource (the first is "
                  + entry_ + ")",
                    "shake the container with one table"
                );
            }
            entry_ = e.keyword();
            readTable(d.optionalSubDict("tabulatedAccelerationSourceCoeffs"));
        }
        return;
    }
}


void Foam::ekijoka::frameAcceleration::readTable(const dictionary& coeffs)
{
    const string key = entry_ + ".timeDataFileName";
    if (!coeffs.found("timeDataFileName"))
    {
        inputError
        (
            dictFile_, key, "missing required key",
            "add an entry like 'timeDataFileName \"<constant>/acceleration.dat\";'"
        );
    }
    const fileName file = coeffs.get<fileName>("timeDataFileName").expand();
    IFstream is(file);
    if (!is.good())
    {
        inputError
        (
            dictFile_, key, "file \"" + file + "\" not found",
            "write the table (t ((ax ay az) (Ox Oy Oz) (dOx dOy dOz))) there"
        );
    }
    const List<Tuple2<scalar, Vector<vector>>> rows(is);
    if (rows.size() < 2)
    {
        inputError
        (
            dictFile_, key, "the table \"" + file + "\" has fewer than 2 rows",
            "tabulate the acceleration over the whole run"
        );
    }
    times_.setSize(rows.size());
    values_.setSize(rows.size());
    forAll(rows, i)
    {
        times_[i] = rows[i].first();
        values_[i] = rows[i].second().x();
        if (mag(rows[i].second().y()) > 0 || mag(rows[i].second().z()) > 0)
        {
            inputError
            (
                dictFile_, key,
                "the table \"" + file + "\" rotates the frame at t = "
              + Foam::name(times_[i]) + " (the grains would miss its "
                "Coriolis and centrifugal forces)",
                "shake by translation only: Omega and dOmega/dt (0 0 0)"
            );
        }
    }
}


Foam::vector Foam::ekijoka::frameAcceleration::value(const scalar t) const
{
    if (!active()) return Zero;
    // a time a rounding past the table's end (a sum of steps) is at its end
    const scalar tol = 1e-9*max(mag(times_.last()), 1);
    if (t < times_.first() - tol || t > times_.last() + tol)
    {
        inputError
        (
            dictFile_, entry_ + ".timeDataFileName",
            "time " + Foam::name(t) + " is outside the table ("
          + Foam::name(times_.first()) + " to " + Foam::name(times_.last())
          + " s)",
            "tabulate the acceleration up to endTime (a(t) = 0 after the shaking)"
        );
    }
    // At the table's ends return its end rows: interpolateSplineXY, which
    // the fvOption (tabulated6DoFAcceleration) uses, reads the row before the
    // first at t == times_.first() (out of bounds: valgrind showed it, and it
    // crashed a CI run at t = 0). Inside, the fvOption's own interpolation,
    // so both codes see one value.
    if (t <= times_.first()) return values_.first();
    if (t >= times_.last()) return values_.last();
    return interpolateSplineXY(t, times_, values_);
}


void Foam::ekijoka::frameAcceleration::print() const
{
    if (!active()) return;
    Info<< "ekijoka: the container is shaken (" << dictFile_ << " " << entry_
        << ", " << times_.size() << " rows from " << times_.first() << " to "
        << times_.last() << " s): the particles get -(m + m_V) a(t) and the "
        << "virtual mass g - a(t)" << endl;
}
