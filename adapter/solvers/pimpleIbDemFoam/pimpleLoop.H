//- pimpleFoam's PIMPLE loop (v1912 pimpleFoam.C) and, before the first
//  momentum equation of a step, the first pressure guess (pressureGuess.H);
//  a fragment of its own so that the solver's main file stays control flow.
while (pimple.loop())
{
    if (pimple.firstIter() || moveMeshOuterCorrectors)
    {
        // Do any mesh changes
        mesh.controlledUpdate();

        if (mesh.changing())
        {
            MRF.update();

            if (correctPhi)
            {
                // Calculate absolute flux
                // from the mapped surface velocity
                phi = mesh.Sf() & Uf();

                #include "correctPhi.H"

                // Make the flux relative to the mesh motion
                fvc::makeRelative(phi, U);
            }

            if (checkMeshCourantNo)
            {
                #include "meshCourantNo.H"
            }
        }
    }

    if (pimple.firstIter())
    {
        volScalarField& pGuessed = p;
        #include "pressureGuess.H"
    }

    #include "UEqn.H"

    // --- Pressure corrector loop
    while (pimple.correct())
    {
        #include "pEqn.H"
    }

    if (pimple.turbCorr())
    {
        laminarTransport.correct();
        turbulence->correct();
    }
}
