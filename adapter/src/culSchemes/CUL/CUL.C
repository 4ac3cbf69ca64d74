/*---------------------------------------------------------------------------*\
    Ekijoka: CUL advection scheme (see CUL.H)
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CUL.H"
#include "fvMesh.H"
#include "gaussGrad.H"
#include "linear.H"
#include "surfaceInterpolate.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// phi_f - phi_C for one face: QUICKEST, optionally ULTIMATE-limited.
// dGradC = d & grad(phi)_C, c = face Courant number.
inline Foam::scalar culFaceCorrection
(
    const Foam::scalar phiC,
    const Foam::scalar phiD,
    const Foam::scalar dGradC,
    const Foam::scalar c,
    const bool bounded
)
{
    const Foam::scalar corr =
        (1 - c)*(1 - 2*c)/6*(phiD - phiC) + (1 - c*c)/3*dGradC;

    if (!bounded)
    {
        return corr;
    }

    // Normalised variables about the virtual far-upwind value phiU
    const Foam::scalar range = 2*dGradC;  // phi_D - phi_U
    if (range == 0)
    {
        return 0;  // flat or an extremum: upwind
    }
    const Foam::scalar phiU = phiD - range;
    const Foam::scalar tC = (phiC - phiU)/range;
    if (!(tC > 0 && tC < 1))
    {
        return 0;  // not monotone: upwind
    }

    // ULTIMATE: phi~_C <= phi~_f <= min(1, phi~_C/c)
    const Foam::scalar upper = (c > tC) ? tC/c : 1;
    const Foam::scalar tF =
        Foam::min(Foam::max((phiC + corr - phiU)/range, tC), upper);

    return phiU + tF*range - phiC;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Type>
Foam::CUL<Type>::CUL
(
    const fvMesh& mesh,
    const surfaceScalarField& faceFlux,
    Istream& schemeData,
    const bool bounded
)
:
    upwind<Type>(mesh, faceFlux),
    gradSchemeName_(schemeData.eof() ? word::null : word(schemeData)),
    bounded_(bounded)
{
    const dimensionSet& dims = faceFlux.dimensions();
    if (dims != dimVelocity*dimArea && dims != dimDensity*dimVelocity*dimArea)
    {
        FatalIOErrorInFunction(schemeData)
            << "CUL: flux " << faceFlux.name() << " has dimensions " << dims
            << "; fix: use a volumetric flux [m^3/s] or a mass flux [kg/s]"
            << " (with the density field named rho)"
            << exit(FatalIOError);
    }
}


template<class Type>
Foam::CUL<Type>::CUL(const fvMesh& mesh, Istream& schemeData)
:
    CUL<Type>
    (
        mesh,
        mesh.lookupObject<surfaceScalarField>(word(schemeData)),
        schemeData,
        false
    )
{}


template<class Type>
Foam::CUL<Type>::CUL
(
    const fvMesh& mesh,
    const surfaceScalarField& faceFlux,
    Istream& schemeData
)
:
    CUL<Type>(mesh, faceFlux, schemeData, false)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Type>
Foam::tmp<Foam::surfaceScalarField> Foam::CUL<Type>::faceCourant() const
{
    const fvMesh& mesh = this->mesh();
    const surfaceScalarField& faceFlux = this->faceFlux_;

    tmp<surfaceScalarField> tUflux(faceFlux);
    if (faceFlux.dimensions() == dimDensity*dimVelocity*dimArea)
    {
        // The mass flux's density, by the name CoBlended also assumes
        const volScalarField& rho = mesh.lookupObject<volScalarField>("rho");
        tUflux = faceFlux/fvc::interpolate(rho);
    }

    return
        mesh.time().deltaT()*mesh.nonOrthDeltaCoeffs()*mag(tUflux)
       /mesh.magSf();
}


template<class Type>
Foam::tmp<Foam::volVectorField> Foam::CUL<Type>::gradient
(
    const volScalarField& vf
) const
{
    const fvMesh& mesh = this->mesh();

    if (gradSchemeName_.empty())
    {
        // Central gradient: what makes the 1-D scheme exactly cubic
        return fv::gaussGrad<scalar>(mesh).grad(vf, "grad(" + vf.name() + ')');
    }

    return fv::gradScheme<scalar>::New
    (
        mesh,
        mesh.gradScheme(gradSchemeName_)
    )().grad(vf, gradSchemeName_);
}


template<class Type>
void Foam::CUL<Type>::componentCorrection
(
    const volScalarField& vf,
    const surfaceScalarField& Co,
    surfaceScalarField& corr
) const
{
    const fvMesh& mesh = this->mesh();
    const surfaceScalarField& faceFlux = this->faceFlux_;
    const labelUList& owner = mesh.owner();
    const labelUList& neighbour = mesh.neighbour();
    const volVectorField& C = mesh.C();

    tmp<volVectorField> tgrad(gradient(vf));
    const volVectorField& grad = tgrad();

    forAll(faceFlux, facei)
    {
        // Upwind cell as in upwind::weights (pos0)
        const bool fromOwner = faceFlux[facei] >= 0;
        const label c = fromOwner ? owner[facei] : neighbour[facei];
        const label d = fromOwner ? neighbour[facei] : owner[facei];

        corr[facei] = culFaceCorrection
        (
            vf[c],
            vf[d],
            (C[d] - C[c]) & grad[c],
            Co[facei],
            bounded_
        );
    }

    surfaceScalarField::Boundary& bCorr = corr.boundaryFieldRef();

    forAll(bCorr, patchi)
    {
        if (!bCorr[patchi].coupled())
        {
            continue;  // boundary value, no correction
        }

        const fvPatch& patch = mesh.boundary()[patchi];
        const labelUList& faceCells = patch.faceCells();
        const scalarField& pFlux = faceFlux.boundaryField()[patchi];
        const scalarField& pCo = Co.boundaryField()[patchi];
        const scalarField vfNei(vf.boundaryField()[patchi].patchNeighbourField());
        const vectorField gradNei
        (
            grad.boundaryField()[patchi].patchNeighbourField()
        );
        const vectorField delta(patch.delta());  // owner -> neighbour centre

        forAll(faceCells, facei)
        {
            const label own = faceCells[facei];

            if (pFlux[facei] >= 0)
            {
                bCorr[patchi][facei] = culFaceCorrection
                (
                    vf[own],
                    vfNei[facei],
                    delta[facei] & grad[own],
                    pCo[facei],
                    bounded_
                );
            }
            else
            {
                bCorr[patchi][facei] = culFaceCorrection
                (
                    vfNei[facei],
                    vf[own],
                    -delta[facei] & gradNei[facei],
                    pCo[facei],
                    bounded_
                );
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Foam::tmp<Foam::GeometricField<Type, Foam::fvsPatchField, Foam::surfaceMesh>>
Foam::CUL<Type>::correction
(
    const GeometricField<Type, fvPatchField, volMesh>& vf
) const
{
    const fvMesh& mesh = this->mesh();

    tmp<GeometricField<Type, fvsPatchField, surfaceMesh>> tsfCorr
    (
        new GeometricField<Type, fvsPatchField, surfaceMesh>
        (
            IOobject
            (
                "CUL::correction(" + vf.name() + ')',
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh,
            dimensioned<Type>(vf.name(), vf.dimensions(), Zero)
        )
    );
    GeometricField<Type, fvsPatchField, surfaceMesh>& sfCorr = tsfCorr.ref();

    const tmp<surfaceScalarField> tCo(faceCourant());

    surfaceScalarField cmptCorr
    (
        IOobject
        (
            "CUL::componentCorrection",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh,
        dimensionedScalar(vf.dimensions(), Zero)
    );

    for (direction cmpt = 0; cmpt < pTraits<Type>::nComponents; ++cmpt)
    {
        componentCorrection(vf.component(cmpt), tCo(), cmptCorr);
        sfCorr.replace(cmpt, cmptCorr);
    }

    return tsfCorr;
}


// * * * * * * * * * * * * * * * * Registration  * * * * * * * * * * * * * * //

namespace Foam
{
    makeSurfaceInterpolationScheme(CUL)
    makeSurfaceInterpolationScheme(CULbounded)
}

// ************************************************************************* //
