/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::runProgress

Description
    Progress of a long run, one line at a sensible rate: every `interval`
    seconds of wall time (10 s), at write times (at most once a second, so
    that a case writing every step does not print every step) and at the
    last step:

        ekijoka: progress: t = 0.25 s of 0.6 s (41.7 %), elapsed 0:01:10,
        left 0:01:38

    (one line; the percentage is of endTime, so a restarted run continues
    from where it stopped). The time left assumes the rest of the run goes at the mean
    rate so far.

\*---------------------------------------------------------------------------*/

#ifndef ekijoka_runProgress_H
#define ekijoka_runProgress_H

#include "Ostream.H"
#include "scalar.H"
#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <string>

namespace Foam
{
namespace ekijoka
{

class runProgress
{
    using clock = std::chrono::steady_clock;

    clock::time_point start_;
    clock::time_point last_;
    double startTime_;
    double interval_;

    static double seconds(clock::duration d)
    {
        return std::chrono::duration<double>(d).count();
    }

    static std::string hms(double s)
    {
        const long t = std::lround(s);
        char buf[32];
        std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t/3600, (t/60)%60, t%60);
        return buf;
    }

public:

    //- Starts the clock; startTime is the simulated time of the start
    explicit runProgress(const double startTime, const double interval = 10)
    :
        start_(clock::now()),
        last_(start_),
        startTime_(startTime),
        interval_(interval)
    {}

    //- After a step to simulated time t of endTime
    void update(Ostream& os, const double t, const double endTime, const bool writeTime)
    {
        const clock::time_point now = clock::now();
        const double sinceLast = seconds(now - last_);
        const bool last = t >= endTime*(1 - 1e-12);
        if (!(last || sinceLast >= interval_ || (writeTime && sinceLast >= 1)))
        {
            return;
        }
        last_ = now;
        const double elapsed = seconds(now - start_);
        const double done = t - startTime_;
        const double left = done > 0 ? elapsed*(endTime - t)/done : 0;
        char pct[32];
        std::snprintf(pct, sizeof pct, "%.1f", endTime > 0 ? 100*t/endTime : 100.0);
        os  << "ekijoka: progress: t = " << t << " s of " << endTime << " s ("
            << pct << " %), elapsed " << hms(elapsed).c_str()
            << ", left " << hms(std::max(left, 0.0)).c_str() << endl;
    }
};

} // End namespace ekijoka
} // End namespace Foam

#endif
