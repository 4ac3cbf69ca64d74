#include "prescribedLoad.H"
#include "dictionaryChecks.H"

Foam::ekijoka::prescribedLoad::prescribedLoad
(
    const dictionary& dict,
    const fileName& dictFile
)
:
    weightFactor_(0),
    force_(Zero),
    torque_(Zero)
{
    checkKeys(dict, {"weightFactor", "force", "torque"}, dictFile);
    weightFactor_ = readOptional<scalar>(dict, "weightFactor", 0.0, dictFile);
    force_ = readOptional<vector>(dict, "force", vector::zero, dictFile);
    torque_ = readOptional<vector>(dict, "torque", vector::zero, dictFile);
}


void Foam::ekijoka::prescribedLoad::addTo
(
    particleCloud& cloud,
    const boolList& owned,
    const vector& g
) const
{
    forAll(cloud.id, i)
    {
        if (!owned[i]) continue;
        cloud.force[i] += force_ - weightFactor_*cloud.mass(i)*g;
        cloud.torque[i] += torque_;
    }
}


void Foam::ekijoka::prescribedLoad::print(Ostream& os) const
{
    os  << "weightFactor " << weightFactor_
        << ", force " << force_ << " N, torque " << torque_ << " N m";
}
