//- postProcessing/advection.dat on the master: time min max L2 integral

autoPtr<OFstream> normsFile;
if (Pstream::master())
{
    const fileName dir(runTime.globalPath()/"postProcessing");
    mkDir(dir);
    normsFile.reset(new OFstream(dir/"advection.dat"));
    normsFile().precision(17);
    normsFile() << "# time min max L2 integral" << nl;
}
const scalar totalVolume = gSum(mesh.V());

#include "writeNorms.H"
