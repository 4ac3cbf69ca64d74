//- T (advected), U (fixed), phi (read if present, else fvc::flux(U))

Info<< "Reading field T\n" << endl;
volScalarField T
(
    IOobject("T", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::NO_WRITE),
    mesh
);

// Coupled patch values as read may be stale (decomposePar writes processorCyclic
// values from the owner side): take them from the neighbours before first use
T.correctBoundaryConditions();
U.correctBoundaryConditions();

const surfaceScalarField phi
(
    IOobject("phi", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::NO_WRITE),
    fvc::flux(U)
);
