/*---------------------------------------------------------------------------*\
Class
    Foam::ekijoka::particleWriter

Description
    Particle output at the solver's write times (master rank only; the cloud
    is the same on every rank):
      - VTK/particles_<timeIndex>.vtk: legacy VTK, one vertex per particle with
        id, radius, density, velocity, omega, force, torque (ParaView, meshio);
      - VTK/particles.vtk.series: the time of each file, for ParaView;
      - postProcessing/particles.csv: one row per particle and write time,
        time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz,radius,density.
    Values are written with 17 significant digits (round trip exact).

SourceFiles
    particleWriter.C
\*---------------------------------------------------------------------------*/

#ifndef ekijoka_particleWriter_H
#define ekijoka_particleWriter_H

#include "particleCloud.H"
#include "fileName.H"
#include "DynamicList.H"
#include "Tuple2.H"

namespace Foam
{
namespace ekijoka
{

class particleWriter
{
    fileName caseDir_;
    DynamicList<Tuple2<scalar, fileName>> series_;

    void writeVtk
    (
        const fileName& file,
        const particleCloud& cloud,
        const vectorField& force,
        const vectorField& torque
    ) const;

    void appendCsv
    (
        const scalar time,
        const particleCloud& cloud,
        const vectorField& force,
        const vectorField& torque
    ) const;

    void writeSeries() const;

public:

    //- Output under caseDir; on a fresh start (not a restart) the CSV
    //  starts anew
    particleWriter(const fileName& caseDir, const bool restart);

    //- Write the cloud with the total (summed over ranks) loads
    void write
    (
        const scalar time,
        const label timeIndex,
        const particleCloud& cloud,
        const vectorField& force,
        const vectorField& torque
    );
};

} // End namespace ekijoka
} // End namespace Foam

#endif
