/*---------------------------------------------------------------------------*\
Description
    Errors in the user's input: one line naming the file, the key and the fix,
    then a non-zero exit on every rank.

    OpenFOAM's FatalIOError prints a multi-line banner; ours is one line that a
    user (or a test) can read at a glance:

        ekijoka: error: constant/demProperties: deck: file "DEM/in.x" not found;
        fix: set deck to the LIGGGHTS input deck, relative to the case

    (printed as a single line).

SourceFiles
    inputError.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_inputError_H
#define ekijoka_inputError_H

#include "string.H"

namespace Foam
{
namespace ekijoka
{

//- Report an input error known to every rank, and exit with status 1
[[noreturn]] void inputError
(
    const string& file,
    const string& key,
    const string& problem,
    const string& fix
);

//- Same, for an error seen by one rank only: aborts the whole MPI job
[[noreturn]] void inputErrorLocal
(
    const string& file,
    const string& key,
    const string& problem,
    const string& fix
);

//- Exit every rank with the given status (collective)
[[noreturn]] void exitAll(const int status);

} // End namespace ekijoka
} // End namespace Foam

#endif
