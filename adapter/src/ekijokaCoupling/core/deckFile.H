/*---------------------------------------------------------------------------*\
Description
    The LIGGGHTS deck named by the `deck` entry of constant/demProperties:
    relative to the case (or absolute), a readable file. Shared by the
    coupled solvers (demCoupling) and the grains-only run (demOnlyRun), so
    both refuse a bad deck with the same line.

\*---------------------------------------------------------------------------*/

#ifndef ekijoka_deckFile_H
#define ekijoka_deckFile_H

#include "dictionaryChecks.H"
#include "OSspecific.H"
#include <fstream>

namespace Foam
{
namespace ekijoka
{

//- The deck's full path; deckName is set to the entry as written
inline fileName readDeck
(
    const dictionary& dict,
    const fileName& dictFile,
    const fileName& caseDir,
    fileName& deckName
)
{
    deckName = readRequired<fileName>(dict, "deck", dictFile, "deck \"DEM/in.liggghts\";");
    const fileName deck = deckName.isAbsolute() ? deckName : caseDir/deckName;
    if (isDir(deck))
    {
        inputError
        (
            dictFile, "deck", "\"" + deckName + "\" is a directory, not a deck",
            "set deck to the LIGGGHTS input file itself"
        );
    }
    if (!isFile(deck))
    {
        inputError
        (
            dictFile, "deck", "file \"" + deckName + "\" not found (" + deck + ")",
            "set deck to the LIGGGHTS input deck, relative to the case directory"
        );
    }
    if (!std::ifstream(deck).good())
    {
        inputError
        (
            dictFile, "deck", "file \"" + deckName + "\" cannot be read",
            "make it readable (chmod u+r " + deckName + ")"
        );
    }
    return deck;
}

} // End namespace ekijoka
} // End namespace Foam

#endif
