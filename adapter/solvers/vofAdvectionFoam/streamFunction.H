/*---------------------------------------------------------------------------*\
    Ekijoka: volume-fraction advection with a prescribed velocity
    SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::streamFunction

Description
    A 2-D flow in the x-y plane given by a stream function psi(x, y, t),
    u = dpsi/dy, v = -dpsi/dx (see vofAdvectionFoam.C for the types). set()
    fills the face fluxes as circulations of (0, 0, psi), which makes them
    divergence-free to round-off, and U with the exact cell velocity.

\*---------------------------------------------------------------------------*/

#ifndef streamFunction_H
#define streamFunction_H

#include "fvCFD.H"
#include "mathematicalConstants.H"

namespace Foam
{

class streamFunction
{
    word type_;
    bool rotation_;  // type_ == "rotation", not compared per face
    vector origin_;
    scalar omega_;
    scalar radius_;
    scalar period_;

    //- Time factor of singleVortex
    scalar timeFactor(const scalar t) const
    {
        return Foam::cos(constant::mathematical::pi*t/period_);
    }

public:

    explicit streamFunction(const dictionary& dict)
    :
        type_(dict.get<word>("type")),
        rotation_(type_ == "rotation"),
        origin_(dict.getOrDefault<vector>("origin", vector(0.5, 0.5, 0))),
        omega_(dict.getOrDefault<scalar>("omega", 0)),
        radius_(dict.getOrDefault<scalar>("radius", GREAT)),
        period_(dict.getOrDefault<scalar>("period", 1))
    {
        if (type_ != "rotation" && type_ != "singleVortex")
        {
            FatalIOErrorInFunction(dict)
                << "prescribedVelocity: type: unknown '" << type_
                << "'; fix: use rotation or singleVortex" << exit(FatalIOError);
        }
        Info<< "vofAdvectionFoam: prescribed velocity " << type_ << endl;
    }

    scalar psi(const point& p, const scalar t) const
    {
        using constant::mathematical::pi;
        if (rotation_)
        {
            const scalar r2 =
                sqr(p.x() - origin_.x()) + sqr(p.y() - origin_.y());
            return -0.5*omega_*min(r2, sqr(radius_));
        }
        return sqr(sin(pi*p.x()))*sqr(sin(pi*p.y()))*timeFactor(t)/pi;
    }

    vector velocity(const point& p, const scalar t) const
    {
        using constant::mathematical::pi;
        if (rotation_)
        {
            const vector r(p.x() - origin_.x(), p.y() - origin_.y(), 0);
            return (magSqr(r) < sqr(radius_) ? omega_ : 0)*vector(-r.y(), r.x(), 0);
        }
        const scalar f = timeFactor(t);
        return f*vector
        (
            sqr(sin(pi*p.x()))*sin(2*pi*p.y()),
           -sin(2*pi*p.x())*sqr(sin(pi*p.y())),
            0
        );
    }

    //- Circulation of (0, 0, psi) round face facei (points in the order that
    //  gives the face normal by the right-hand rule)
    scalar faceFlux
    (
        const faceList& faces,
        const pointField& pts,
        const label facei,
        const scalar t
    ) const
    {
        const face& f = faces[facei];
        scalar flux = 0;
        forAll(f, k)
        {
            const point& a = pts[f[k]];
            const point& b = pts[f.nextLabel(k)];
            flux += psi(0.5*(a + b), t)*(b.z() - a.z());
        }
        return flux;
    }

    void set(const scalar t, volVectorField& U, surfaceScalarField& phi) const
    {
        const fvMesh& mesh = U.mesh();
        const faceList& faces = mesh.faces();
        const pointField& pts = mesh.points();
        scalarField& phiI = phi.primitiveFieldRef();
        forAll(phiI, facei)
        {
            phiI[facei] = faceFlux(faces, pts, facei, t);
        }
        forAll(phi.boundaryField(), patchi)
        {
            fvsPatchScalarField& pp = phi.boundaryFieldRef()[patchi];
            const label start = mesh.boundary()[patchi].start();
            forAll(pp, i)
            {
                pp[i] = faceFlux(faces, pts, start + i, t);
            }
        }
        vectorField& UI = U.primitiveFieldRef();
        forAll(UI, celli)
        {
            UI[celli] = velocity(mesh.C()[celli], t);
        }
        forAll(U.boundaryField(), patchi)
        {
            fvPatchVectorField& Up = U.boundaryFieldRef()[patchi];
            const vectorField& Cf = mesh.boundary()[patchi].Cf();
            forAll(Up, i)
            {
                Up[i] = velocity(Cf[i], t);
            }
        }
        U.correctBoundaryConditions();  // processor patches: neighbour cells
    }
};

} // End namespace Foam

#endif
