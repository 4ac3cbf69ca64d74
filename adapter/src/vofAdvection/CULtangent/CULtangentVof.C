/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CULtangentVof.H"
#include "addToRunTimeSelectionTable.H"
#include "calculatedFvPatchFields.H"
#include "emptyFvPatchFields.H"
#include "volPointInterpolation.H"
#include "emptyFvPatch.H"
#include "boundBox.H"
#include "inputError.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(CULtangentVof, 0);
    addToRunTimeSelectionTable(vofAdvection, CULtangentVof, dictionary);
}


namespace
{
    Foam::scalar readChecked
    (
        const Foam::dictionary& dict,
        const Foam::word& key,
        const Foam::scalar deflt,
        const Foam::scalar lo,
        const Foam::scalar hi,
        const Foam::string& keyPath
    )
    {
        using namespace Foam;
        const scalar v = dict.getOrDefault<scalar>(key, deflt);
        if (!(v > lo && v < hi))
        {
            ekijoka::inputError
            (
                "system/fvSolution", keyPath,
                "must be in (" + Foam::name(lo) + ", " + Foam::name(hi)
              + "), got " + Foam::name(v),
                "use e.g. " + key + " " + Foam::name(deflt) + ";"
            );
        }
        return v;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::CULtangentVof::CULtangentVof
(
    volScalarField& alpha1,
    const surfaceScalarField& phi,
    const volVectorField& U,
    const dictionary& dict
)
:
    CULvof(alpha1, phi, U, dict),
    epsilon_
    (
        readChecked(dict, "epsilon", 1e-6, 1e-12, 0.5, keyPath("epsilon"))
    ),
    profile_
    (
        mesh_.solutionD(),
        readChecked(dict, "beta", 8, 0, 1e3, keyPath("beta")),
        2   // Gauss points per tangential direction (3 gained < 2 % in E1)
    ),
    cellWidth_
    (
        IOobject("CULtangentCellWidth", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedVector(dimLength, Zero),
        reconstructionPatchTypes(alpha1)
    ),
    normal_
    (
        IOobject("CULtangentNormal", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedVector(dimless, Zero),
        reconstructionPatchTypes(alpha1)
    ),
    offset_
    (
        IOobject("CULtangentOffset", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar(dimless, Zero),
        reconstructionPatchTypes(alpha1)
    ),
    gradFaces_(nonEmptyCellFaces(mesh_)),
    divFlux_(mesh_.nCells()),
    divPhi_(mesh_.nCells()),
    waterOut_(mesh_.nCells()),
    airOut_(mesh_.nCells())
{
    // Cell widths from the cells' bounding boxes (Cartesian cells)
    vector solved(Zero);
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        solved[d] = mesh_.solutionD()[d] == 1 ? 1 : 0;
    }
    vectorField& width = cellWidth_.primitiveFieldRef();
    forAll(width, celli)
    {
        const boundBox bb
        (
            mesh_.cells()[celli].points(mesh_.faces(), mesh_.points()),
            false
        );
        width[celli] = cmptMultiply(bb.span(), solved);
    }
    cellWidth_.correctBoundaryConditions();

    Info<< "vofAdvection: CULtangent (THINC fluxes in directional sweeps)"
        << " beta " << profile_.beta() << ", epsilon " << epsilon_ << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::wordList Foam::CULtangentVof::reconstructionPatchTypes
(
    const volScalarField& alpha1
)
{
    // alpha1's coupled (processor, cyclic) and empty patches, so that the
    // upwind cell across a coupled face is seen; calculated elsewhere (not
    // used)
    wordList types(alpha1.boundaryField().size());
    forAll(types, patchi)
    {
        const fvPatchScalarField& pf = alpha1.boundaryField()[patchi];
        types[patchi] =
            pf.coupled() || isA<emptyFvPatchScalarField>(pf)
          ? pf.type()
          : calculatedFvPatchScalarField::typeName;
    }
    return types;
}


Foam::labelListList Foam::CULtangentVof::nonEmptyCellFaces
(
    const fvMesh& mesh
)
{
    auto onEmpty = [&mesh](const label facei)
    {
        return
            !mesh.isInternalFace(facei)
         && isA<emptyFvPatch>
            (
                mesh.boundary()[mesh.boundaryMesh().whichPatch(facei)]
            );
    };
    const cellList& cells = mesh.cells();
    labelListList faces(cells.size());
    forAll(cells, celli)
    {
        labelList& keep = faces[celli];
        keep = cells[celli];
        label nKeep = 0;
        for (const label facei : cells[celli])
        {
            if (!onEmpty(facei))
            {
                keep[nKeep++] = facei;
            }
        }
        keep.resize(nKeep);
    }
    return faces;
}


void Foam::CULtangentVof::reconstruct()
{
    // grad(alpha) from the vertex values, in the interface cells only:
    // face value = mean of its points, then Gauss (Youngs' stencil on a
    // uniform Cartesian mesh). The faces of an empty patch are left out:
    // on a Cartesian mesh their area is along the empty direction only,
    // whose width is 0, so they add nothing to the gradient in unit
    // coordinates.
    tmp<pointScalarField> tpa
    (
        volPointInterpolation::New(mesh_).interpolate(alpha1_)
    );
    const scalarField& pa = tpa().primitiveField();
    const faceList& faces = mesh_.faces();
    const labelUList& own = mesh_.owner();
    const vectorField& Sf = mesh_.faceAreas();
    const scalarField& V = mesh_.V();

    const scalarField& alpha = alpha1_.primitiveField();
    const vectorField& width = cellWidth_.primitiveField();
    vectorField& n = normal_.primitiveFieldRef();
    scalarField& d = offset_.primitiveFieldRef();
    forAll(n, celli)
    {
        n[celli] = Zero;
        d[celli] = 0;
        if (!(alpha[celli] > epsilon_ && alpha[celli] < 1 - epsilon_))
        {
            continue;
        }
        vector grad(Zero);
        for (const label facei : gradFaces_[celli])
        {
            const face& f = faces[facei];
            scalar mean = 0;
            forAll(f, i)
            {
                mean += pa[f[i]];
            }
            mean /= f.size();
            grad += (own[facei] == celli ? mean : -mean)*Sf[facei];
        }
        // The gradient in the cell's unit coordinates
        const vector g(cmptMultiply(grad/V[celli], width[celli]));
        const scalar magG = mag(g);
        if (magG > 1e-14)
        {
            n[celli] = g/magG;
            d[celli] = profile_.offset(n[celli], alpha[celli]);
        }
    }
    normal_.correctBoundaryConditions();
    offset_.correctBoundaryConditions();
}


Foam::scalar Foam::CULtangentVof::fluxFraction
(
    const scalar alpha,
    const vector& n,
    const scalar d,
    const direction s,
    const bool plusSide,
    const scalar c
) const
{
    scalar F = alpha*c;  // upwind: a pure cell, or no normal
    if (magSqr(n) > 0.5)
    {
        vector lo(Zero), hi(vector::one);
        if (plusSide)
        {
            lo[s] = max(1 - c, scalar(0));
        }
        else
        {
            hi[s] = min(c, scalar(1));
        }
        F = profile_.integral(n, d, lo, hi);
    }
    // Neither more water nor more air than the cell holds
    return min(max(F, max(scalar(0), c - (1 - alpha))), min(alpha, c));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::CULtangentVof::advect()
{
    // Weymouth & Yue's indicator at the start of the step, for all sweeps
    const scalarField indicator(pos0(alpha1_.primitiveField() - 0.5));
    const scalar deltaT = mesh_.time().deltaTValue();

    alphaPhi_ = dimensionedScalar(alphaPhi_.dimensions(), Zero);
    scalarField& alpha = alpha1_.primitiveFieldRef();
    for (const label s : sweeps_.order())
    {
        const surfaceScalarField phiS(sweeps_.flux(phi_, s));
        reconstruct();
        tmp<surfaceScalarField> tflux(sweepFlux(phiS));
        limitOutflow(phiS, tflux.ref());

        divergences(tflux(), phiS);
        forAll(alpha, celli)
        {
            alpha[celli] -=
                deltaT*(divFlux_[celli] - indicator[celli]*divPhi_[celli]);
        }
        alpha1_.correctBoundaryConditions();
        alphaPhi_ += tflux();
    }
}


void Foam::CULtangentVof::divergences
(
    const surfaceScalarField& flux,
    const surfaceScalarField& phiS
) const
{
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const scalarField& fluxI = flux.primitiveField();
    const scalarField& phiI = phiS.primitiveField();
    divFlux_ = 0;
    divPhi_ = 0;
    forAll(own, facei)
    {
        divFlux_[own[facei]] += fluxI[facei];
        divFlux_[nei[facei]] -= fluxI[facei];
        divPhi_[own[facei]] += phiI[facei];
        divPhi_[nei[facei]] -= phiI[facei];
    }
    forAll(mesh_.boundary(), patchi)
    {
        const labelUList& faceCells = mesh_.boundary()[patchi].faceCells();
        const scalarField& fp = flux.boundaryField()[patchi];
        const scalarField& php = phiS.boundaryField()[patchi];
        forAll(faceCells, i)
        {
            divFlux_[faceCells[i]] += fp[i];
            divPhi_[faceCells[i]] += php[i];
        }
    }
    const tmp<DimensionedField<scalar, volMesh>> tV(mesh_.Vsc());
    divFlux_ /= tV().field();
    divPhi_ /= tV().field();
}


// ************************************************************************* //
