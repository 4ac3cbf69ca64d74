/*---------------------------------------------------------------------------*\
Description
    Reading a case dictionary with errors a user can act on: unknown keys
    (typos) are refused with the list of valid ones, missing or mistyped
    values name the key and an example of the right form. Every error is one
    line (inputError), never OpenFOAM's multi-line banner.

\*---------------------------------------------------------------------------*/

#ifndef ekijoka_dictionaryChecks_H
#define ekijoka_dictionaryChecks_H

#include "dictionary.H"
#include "inputError.H"
#include "OStringStream.H"
#include "error.H"
#include "Switch.H"
#include <initializer_list>

namespace Foam
{
namespace ekijoka
{

//- "key" for a top-level entry, "sub.key" inside a sub-dictionary
inline string keyPath(const dictionary& dict, const word& key)
{
    return &dict.topDict() == &dict ? string(key) : string(dict.dictName() + "." + key);
}


//- What a value of type T is, for messages (with its article)
template<class T> inline const char* typeText();
template<> inline const char* typeText<scalar>() { return "a number"; }
template<> inline const char* typeText<label>() { return "an integer"; }
template<> inline const char* typeText<vector>() { return "a vector (x y z)"; }
template<> inline const char* typeText<word>() { return "a word"; }
template<> inline const char* typeText<fileName>() { return "a file name"; }
template<> inline const char* typeText<Switch>() { return "a switch (on/off)"; }


//- Refuse entries not in the allowed list (a misspelt key is never ignored)
inline void checkKeys
(
    const dictionary& dict,
    std::initializer_list<word> allowed,
    const fileName& file
)
{
    wordList valid(allowed);
    for (const entry& e : dict)
    {
        if (!valid.found(e.keyword()))
        {
            OStringStream list;
            for (const word& w : valid) list << ' ' << w;
            inputError
            (
                file, keyPath(dict, e.keyword()), "unknown key",
                "check the spelling; valid keys are:" + list.str()
            );
        }
    }
}


//- Read a value; a wrong type is an input error naming the key
template<class T>
T readValue(const dictionary& dict, const word& key, const fileName& file)
{
    const bool throwing = FatalIOError.throwExceptions();
    try
    {
        T value = dict.get<T>(key);
        FatalIOError.throwExceptions(throwing);
        return value;
    }
    catch (const Foam::IOerror& err)
    {
        FatalIOError.throwExceptions(throwing);
        inputError
        (
            file, keyPath(dict, key),
            "cannot read the value as " + string(typeText<T>())
          + " (" + string(err.message()).replaceAll("\n", " ") + ")",
            "give " + string(typeText<T>())
        );
    }
}


//- A required entry: missing is an input error showing an example
template<class T>
T readRequired
(
    const dictionary& dict,
    const word& key,
    const fileName& file,
    const string& example
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        inputError
        (
            file, keyPath(dict, key), "missing required key",
            "add an entry like '" + example + "'"
        );
    }
    return readValue<T>(dict, key, file);
}


//- An optional entry with a default
template<class T>
T readOptional
(
    const dictionary& dict,
    const word& key,
    const T& deflt,
    const fileName& file
)
{
    return dict.found(key, keyType::LITERAL)
        ? readValue<T>(dict, key, file) : deflt;
}

} // End namespace ekijoka
} // End namespace Foam

#endif
