//- Ekijoka: the particles' loads from the kinematic flow: the full pressure
//  rho (p + g.x) (gravity is in p) and the viscosity rho nu
{
    const dimensionedVector g("g", dimAcceleration, scene.g());
    // p and mu over the whole mesh only for a load that reads them
    tmp<volScalarField> pFull, mu;
    if (ib.needsStress())
    {
        pFull = tmp<volScalarField>::New("pFull", rhoIb()*(p + (g & mesh.C())));
        mu = tmp<volScalarField>::New("mu", rhoIb()*laminarTransport.nu());
    }
    ib.computeLoads
    (
        rhoIb(), U,
        pFull.valid() ? pFull() : volScalarField::null(),
        mu.valid() ? mu() : volScalarField::null(),
        scene.g()
    );
    Info<< "ekijoka: IB slip " << ib.slip() << " m/s" << endl;
}
