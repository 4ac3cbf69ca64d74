//- alpha.water (read), U and phi (from the prescribed stream function), the
//  method, and postProcessing/vof.dat

Info<< "Reading field alpha.water\n" << endl;
volScalarField alpha1
(
    IOobject("alpha.water", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);
alpha1.correctBoundaryConditions();

volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedVector(dimVelocity, Zero)
);
surfaceScalarField phi
(
    IOobject("phi", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedScalar(dimVolume/dimTime, Zero)
);
phi.setOriented();  // a flux: its sign follows the face normal

streamFunction flow(mesh.solutionDict().subDict("prescribedVelocity"));
flow.set(runTime.value(), U, phi);
Info<< "vofAdvectionFoam: max |div(phi)| V " << gMax(mag(fvc::div(phi))().primitiveField()*mesh.V().field())
    << " m3/s" << nl << endl;

const label nAlphaSubCycles
(
    mesh.solverDict(alpha1.name()).getOrDefault<label>("nAlphaSubCycles", 1)
);
// A missing or unknown method is a one-line input error
autoPtr<vofAdvection> advector(vofAdvection::New(alpha1, phi, U));

autoPtr<OFstream> vofFile;
if (Pstream::master())
{
    const fileName dir(runTime.globalPath()/"postProcessing");
    mkDir(dir);
    vofFile.reset(new OFstream(dir/"vof.dat"));
    vofFile().precision(17);
    vofFile() << "# time volume min max" << nl;
}
#include "writeVolume.H"
