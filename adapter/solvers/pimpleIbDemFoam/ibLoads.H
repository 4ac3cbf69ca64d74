//- Ekijoka: the particles' loads from the kinematic flow: the full pressure
//  rho (p + g.x) (gravity is in p) and the viscosity rho nu
{
    const dimensionedVector g("g", dimAcceleration, scene.g());
    const volScalarField pFull("pFull", rhoIb()*(p + (g & mesh.C())));
    const volScalarField mu("mu", rhoIb()*laminarTransport.nu());
    ib.computeLoads(rhoIb(), U, pFull, mu, scene.g());
    Info<< "ekijoka: IB slip " << ib.slip() << " m/s" << endl;
}
