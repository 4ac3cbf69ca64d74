//- One line of postProcessing/advection.dat for the current T
{
    const scalarField& Ti = T.primitiveField();
    const scalar L2 = Foam::sqrt(gSum(sqr(Ti)*mesh.V())/totalVolume);
    const scalar integral = gSum(Ti*mesh.V());
    const scalar Tmin = gMin(Ti);
    const scalar Tmax = gMax(Ti);
    if (normsFile.valid())
    {
        normsFile() << runTime.value() << ' ' << Tmin << ' ' << Tmax << ' '
            << L2 << ' ' << integral << endl;
    }
}
