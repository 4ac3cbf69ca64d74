/*---------------------------------------------------------------------------*\
Description
    What makes a written time one a run can resume from, shared by the
    coupled solvers (demCoupling) and the grains-only run (demOnlyRun):
    - the mark <time>/uniform/ekijokaCoupling, written last and at full
      precision (scripts/caseFunctions' resumeTime takes a time with it as
      whole; a run killed while writing leaves none there);
    - a deck that reads the restart it is given: one that created its
      particles afresh (its DEM step is 0) is refused, as it would start the
      grains again from the beginning under a fluid that goes on.

\*---------------------------------------------------------------------------*/

#ifndef ekijoka_restartMark_H
#define ekijoka_restartMark_H

#include "inputError.H"
#include "OFstream.H"
#include "OSspecific.H"

namespace Foam
{
namespace ekijoka
{

//- The mark's file name in <time>/uniform
inline const word& restartMarkName()
{
    static const word name("ekijokaCoupling");
    return name;
}

//- LIGGGHTS's restart file's name in <time>/uniform, beside the mark
inline const word& demRestartName()
{
    static const word name("liggghts.restart");
    return name;
}

//- Write the mark into dir, entries(os) its body: at full precision
//  whatever the case's writePrecision (a restart continues the run it
//  stopped), under a temporary name renamed when complete
template<class Entries>
void writeRestartMark(const fileName& dir, const Entries& entries)
{
    mkDir(dir);
    const fileName partial = dir/(restartMarkName() + ".writing");
    {
        OFstream os(partial);
        os.precision(17);
        os  << "FoamFile { version 2.0; format ascii; class dictionary; object "
            << restartMarkName() << "; }\n";
        entries(os);
    }
    mv(partial, dir/restartMarkName());
}

//- Refuse a deck that, given restartFile, still created its particles
//  (demStep: LIGGGHTS's step after the deck ran)
inline void checkDeckReadsRestart
(
    const fileName& deckName,
    const fileName& restartFile,
    const long demStep
)
{
    if (restartFile.size() && demStep == 0)
    {
        inputError
        (
            deckName, "read_restart",
            "restarting from " + restartFile + ", but the deck created its "
            "particles afresh (the DEM step is 0)",
            "make the deck read_restart ${restartFile} when ${restart} is 1 "
            "and skip its create_box/create_atoms then (README: Restart)"
        );
    }
}

} // End namespace ekijoka
} // End namespace Foam

#endif
