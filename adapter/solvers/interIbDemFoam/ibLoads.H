//- Ekijoka: the particles' loads from the two-phase flow: the full pressure
//  p and the mixture viscosity (gravity g of createFields.H, g - a(t) when
//  shaken: the fvOption sets it)
{
    // the viscosity over the whole mesh only for a load that reads it
    ib.computeLoads
    (
        rho, U, p,
        ib.needsStress() ? mixture.mu()() : volScalarField::null(),
        g.value()
    );
    Info<< "ekijoka: IB slip " << ib.slip() << " m/s" << endl;
}
