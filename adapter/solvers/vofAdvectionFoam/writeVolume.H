//- One line of postProcessing/vof.dat for the current alpha1
{
    const scalar volume = advector->volume();
    const scalar amin = gMin(alpha1.primitiveField());
    const scalar amax = gMax(alpha1.primitiveField());
    if (vofFile.valid())
    {
        vofFile() << runTime.value() << ' ' << volume << ' ' << amin << ' '
            << amax << endl;
    }
    Info<< "Time = " << runTime.timeName() << "  volume " << volume
        << "  min " << amin << "  max " << amax << endl;
}
