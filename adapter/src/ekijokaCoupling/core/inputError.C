#include "inputError.H"
#include "Pstream.H"
#include <mpi.h>
#include <cstdio>
#include <cstdlib>

namespace
{

std::string formatError
(
    const Foam::string& file,
    const Foam::string& key,
    const Foam::string& problem,
    const Foam::string& fix
)
{
    std::string line = "ekijoka: error: " + file;
    if (!key.empty())
    {
        line += ": " + key;
    }
    return line + ": " + problem + "; fix: " + fix;
}

} // End anonymous namespace


void Foam::ekijoka::exitAll(const int status)
{
    std::fflush(stdout);
    std::fflush(stderr);
    if (Pstream::parRun())
    {
        Pstream::exit(status);
    }
    int initialised = 0;
    MPI_Initialized(&initialised);
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (initialised && !finalised)
    {
        // Serial run where LIGGGHTS needed MPI: finalise it quietly
        MPI_Finalize();
    }
    std::exit(status);
}


void Foam::ekijoka::inputError
(
    const string& file,
    const string& key,
    const string& problem,
    const string& fix
)
{
    if (Pstream::master())
    {
        std::fprintf
        (
            stderr, "%s\n", formatError(file, key, problem, fix).c_str()
        );
    }
    exitAll(1);
}


void Foam::ekijoka::inputErrorLocal
(
    const string& file,
    const string& key,
    const string& problem,
    const string& fix
)
{
    std::fprintf(stderr, "%s\n", formatError(file, key, problem, fix).c_str());
    std::fflush(stderr);
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (initialised)
    {
        MPI_Abort(MPI_COMM_WORLD, 1);
    }
    std::exit(1);
}
