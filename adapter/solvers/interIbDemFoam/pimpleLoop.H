//- interFoam's PIMPLE loop (v1912 interFoam.C), unchanged; a fragment of its
//  own so that the solver's main file stays control flow.
while (pimple.loop())
{
    if (pimple.firstIter() || moveMeshOuterCorrectors)
    {
        mesh.update();

        if (mesh.changing())
        {
            // Do not apply previous time-step mesh compression flux
            // if the mesh topology changed
            if (mesh.topoChanging())
            {
                talphaPhi1Corr0.clear();
            }

            gh = (g & mesh.C()) - ghRef;
            ghf = (g & mesh.Cf()) - ghRef;

            MRF.update();

            if (correctPhi)
            {
                phi = mesh.Sf() & Uf();

                #include "correctPhi.H"

                fvc::makeRelative(phi, U);

                mixture.correct();
            }

            if (checkMeshCourantNo)
            {
                #include "meshCourantNo.H"
            }
        }
    }

    #include "alphaControls.H"
    #include "alphaEqnSubCycle.H"

    mixture.correct();

    if (pimple.frozenFlow())
    {
        continue;
    }

    #include "UEqn.H"

    // --- Pressure corrector loop
    while (pimple.correct())
    {
        #include "pEqn.H"
    }

    if (pimple.turbCorr())
    {
        turbulence->correct();
    }
}
