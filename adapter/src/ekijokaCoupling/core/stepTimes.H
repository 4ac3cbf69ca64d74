/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::stepTimes

Description
    Wall-clock time spent per part of a time step (fluid, DEM, exchange, IB),
    printed every step and summed over the run: where the time goes is the
    first thing a user asks of a coupled run.

\*---------------------------------------------------------------------------*/

#ifndef ekijoka_stepTimes_H
#define ekijoka_stepTimes_H

#include "Ostream.H"
#include <chrono>

namespace Foam
{
namespace ekijoka
{

class stepTimes
{
public:

    enum part { fluid, dem, exchange, ib, nParts };

private:

    using clock = std::chrono::steady_clock;

    double step_[nParts] = {0, 0, 0, 0};
    double total_[nParts] = {0, 0, 0, 0};

    static const char* name(const int p)
    {
        static const char* names[nParts] = {"fluid", "DEM", "exchange", "IB"};
        return names[p];
    }

public:

    //- Adds the time from construction to destruction to one part
    class scope
    {
        stepTimes& owner_;
        part part_;
        clock::time_point start_;
    public:
        scope(stepTimes& owner, part p)
        : owner_(owner), part_(p), start_(clock::now()) {}
        ~scope()
        {
            const double s =
                std::chrono::duration<double>(clock::now() - start_).count();
            owner_.step_[part_] += s;
            owner_.total_[part_] += s;
        }
    };

    //- Print this step's split and start the next step
    void printStep(Ostream& os)
    {
        os << "ekijoka: step time [s]:";
        for (int p = 0; p < nParts; ++p)
        {
            os << ' ' << name(p) << ' ' << step_[p];
            step_[p] = 0;
        }
        os << endl;
    }

    void printTotals(Ostream& os) const
    {
        os << "ekijoka: total time [s]:";
        for (int p = 0; p < nParts; ++p)
        {
            os << ' ' << name(p) << ' ' << total_[p];
        }
        os << endl;
    }
};

} // End namespace ekijoka
} // End namespace Foam

#endif
