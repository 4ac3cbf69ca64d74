#include "particleCloud.H"
#include "mathematicalConstants.H"

void Foam::ekijoka::particleCloud::resize(const label n)
{
    id.setSize(n);
    position.setSize(n);
    velocity.setSize(n);
    omega.setSize(n);
    radius.setSize(n);
    density.setSize(n);
    force.setSize(n);
    torque.setSize(n);
    clearLoads();
}


void Foam::ekijoka::particleCloud::clearLoads()
{
    force = Zero;
    torque = Zero;
}


Foam::scalar Foam::ekijoka::particleCloud::mass(const label i) const
{
    return 4.0/3.0*constant::mathematical::pi*pow3(radius[i])*density[i];
}


Foam::scalar Foam::ekijoka::particleCloud::momentOfInertia(const label i) const
{
    return 0.4*mass(i)*sqr(radius[i]);
}
