#include "particleWriter.H"
#include "OSspecific.H"
#include <cstdio>
#include <fstream>
#include <iomanip>

namespace
{

void writeVectors(std::ofstream& os, const char* name, const Foam::vectorField& v)
{
    os << "VECTORS " << name << " double\n";
    for (const Foam::vector& x : v)
    {
        os << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
    }
}

template<class List>
void writeScalars(std::ofstream& os, const char* name, const char* type, const List& s)
{
    os << "SCALARS " << name << ' ' << type << " 1\nLOOKUP_TABLE default\n";
    for (const auto& x : s)
    {
        os << x << '\n';
    }
}

} // End anonymous namespace


Foam::ekijoka::particleWriter::particleWriter
(
    const fileName& caseDir,
    const bool restart
)
:
    caseDir_(caseDir)
{
    mkDir(caseDir_/"VTK");
    mkDir(caseDir_/"postProcessing");
    const fileName csv = caseDir_/"postProcessing"/"particles.csv";
    if (!restart || !isFile(csv))
    {
        std::ofstream os(csv);
        os  << "time,id,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz,tx,ty,tz,radius,density\n";
    }
}


void Foam::ekijoka::particleWriter::writeVtk
(
    const fileName& file,
    const particleCloud& cloud,
    const vectorField& force,
    const vectorField& torque
) const
{
    const label n = cloud.size();
    std::ofstream os(file);
    os << std::setprecision(17);
    os  << "# vtk DataFile Version 3.0\nekijoka particles\nASCII\n"
        << "DATASET UNSTRUCTURED_GRID\nPOINTS " << n << " double\n";
    for (const vector& p : cloud.position)
    {
        os << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    os << "CELLS " << n << ' ' << 2*n << '\n';
    for (label i = 0; i < n; ++i) os << "1 " << i << '\n';
    os << "CELL_TYPES " << n << '\n';
    for (label i = 0; i < n; ++i) os << "1\n";   // VTK_VERTEX
    os << "POINT_DATA " << n << '\n';
    writeScalars(os, "id", "int", cloud.id);
    writeScalars(os, "radius", "double", cloud.radius);
    writeScalars(os, "density", "double", cloud.density);
    writeVectors(os, "velocity", cloud.velocity);
    writeVectors(os, "omega", cloud.omega);
    writeVectors(os, "force", force);
    writeVectors(os, "torque", torque);
}


void Foam::ekijoka::particleWriter::appendCsv
(
    const scalar time,
    const particleCloud& cloud,
    const vectorField& force,
    const vectorField& torque
) const
{
    std::ofstream os
    (
        caseDir_/"postProcessing"/"particles.csv", std::ios::app
    );
    os << std::setprecision(17);
    auto put = [&os](const vector& v)
    {
        os << ',' << v.x() << ',' << v.y() << ',' << v.z();
    };
    forAll(cloud.id, i)
    {
        os << time << ',' << cloud.id[i];
        put(cloud.position[i]);
        put(cloud.velocity[i]);
        put(cloud.omega[i]);
        put(force[i]);
        put(torque[i]);
        os << ',' << cloud.radius[i] << ',' << cloud.density[i] << '\n';
    }
}


void Foam::ekijoka::particleWriter::writeSeries() const
{
    std::ofstream os(caseDir_/"VTK"/"particles.vtk.series");
    os << std::setprecision(17);
    os << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
    forAll(series_, i)
    {
        os  << "    { \"name\" : \"" << series_[i].second()
            << "\", \"time\" : " << series_[i].first() << " }"
            << (i + 1 < series_.size() ? ",\n" : "\n");
    }
    os << "  ]\n}\n";
}


void Foam::ekijoka::particleWriter::write
(
    const scalar time,
    const label timeIndex,
    const particleCloud& cloud,
    const vectorField& force,
    const vectorField& torque
)
{
    const fileName name = "particles_" + Foam::name(timeIndex) + ".vtk";
    writeVtk(caseDir_/"VTK"/name, cloud, force, torque);
    series_.append(Tuple2<scalar, fileName>(time, name));
    writeSeries();
    appendCsv(time, cloud, force, torque);
}
