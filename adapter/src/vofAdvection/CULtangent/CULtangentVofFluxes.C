/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    CULtangentVof's face fluxes of one sweep: each face from its upwind
    cell's profile (processor and cyclic faces from the cell across), then
    the limiter of a cell's outflows (see CULtangentVof.H).

\*---------------------------------------------------------------------------*/

#include "CULtangentVof.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::surfaceScalarField> Foam::CULtangentVof::sweepFlux
(
    const surfaceScalarField& phiS
) const
{
    const scalar deltaT = mesh_.time().deltaTValue();
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const vectorField& Sf = mesh_.Sf().primitiveField();
    const scalarField& magSf = mesh_.magSf().primitiveField();
    const scalarField& alpha = alpha1_.primitiveField();
    const vectorField& width = cellWidth_.primitiveField();
    const vectorField& n = normal_.primitiveField();
    const scalarField& d = offset_.primitiveField();

    tmp<surfaceScalarField> tflux
    (
        new surfaceScalarField
        (
            IOobject("alphaPhiSweep", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedScalar(phiS.dimensions(), Zero)
        )
    );
    surfaceScalarField& flux = tflux.ref();

    // The face's axis: the largest component of its normal
    auto axis = [](const vector& S)
    {
        const vector m(cmptMag(S));
        return direction(m.x() >= max(m.y(), m.z()) ? 0 : (m.y() >= m.z() ? 1 : 2));
    };

    // Upwind cell data (alpha, n, d, width along s) to flux through a face
    // of area magS on the cell's + (plus) or - side along s
    auto faceFlux = [&]
    (
        const scalar ph, const scalar magS, const direction s,
        const bool plusSide, const scalar a, const vector& nc,
        const scalar dc, const scalar h
    )
    {
        const scalar vol = magS*h;
        const scalar c = mag(ph)*deltaT/vol;
        return sign(ph)*fluxFraction(a, nc, dc, s, plusSide, c)*vol/deltaT;
    };

    const scalarField& phiI = phiS.primitiveField();
    scalarField& fluxI = flux.primitiveFieldRef();
    forAll(phiI, facei)
    {
        const scalar ph = phiI[facei];
        if (ph == 0)
        {
            continue;
        }
        const direction s = axis(Sf[facei]);
        // Sf points from owner to neighbour: the owner's + side if Sf_s > 0
        const bool ownPlus = Sf[facei][s] > 0;
        const label c = ph > 0 ? own[facei] : nei[facei];
        fluxI[facei] = faceFlux
        (
            ph, magSf[facei], s, ph > 0 ? ownPlus : !ownPlus,
            alpha[c], n[c], d[c], width[c][s]
        );
    }

    forAll(flux.boundaryField(), patchi)
    {
        const fvsPatchScalarField& php = phiS.boundaryField()[patchi];
        if (php.empty())
        {
            continue;
        }
        fvsPatchScalarField& fp = flux.boundaryFieldRef()[patchi];
        const fvPatch& patch = mesh_.boundary()[patchi];
        const labelUList& faceCells = patch.faceCells();
        const vectorField& pSf = patch.Sf();
        const scalarField& pMagSf = patch.magSf();
        const fvPatchScalarField& alphap = alpha1_.boundaryField()[patchi];

        scalarField alphaN, dN;
        vectorField nN, widthN;
        if (alphap.coupled())
        {
            alphaN = alphap.patchNeighbourField();
            nN = normal_.boundaryField()[patchi].patchNeighbourField();
            dN = offset_.boundaryField()[patchi].patchNeighbourField();
            widthN = cellWidth_.boundaryField()[patchi].patchNeighbourField();
        }

        forAll(fp, i)
        {
            const scalar ph = php[i];
            if (ph == 0)
            {
                continue;
            }
            const direction s = axis(pSf[i]);
            const bool ownPlus = pSf[i][s] > 0;
            const label c = faceCells[i];
            if (ph > 0)
            {
                fp[i] = faceFlux
                (
                    ph, pMagSf[i], s, ownPlus,
                    alpha[c], n[c], d[c], width[c][s]
                );
            }
            else if (alphap.coupled())
            {
                fp[i] = faceFlux
                (
                    ph, pMagSf[i], s, !ownPlus,
                    alphaN[i], nN[i], dN[i], widthN[i][s]
                );
            }
            else
            {
                fp[i] = ph*alphap[i];  // inflow: the boundary value
            }
        }
    }

    return tflux;
}


void Foam::CULtangentVof::limitOutflow
(
    const surfaceScalarField& phiS,
    surfaceScalarField& flux
) const
{
    // The water and the air each cell sends out through its faces of the
    // sweep (one or two; all from its side of the face only)
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    const scalarField& phiI = phiS.primitiveField();
    scalarField& fluxI = flux.primitiveFieldRef();
    scalarField& waterOut = waterOut_;
    scalarField& airOut = airOut_;
    waterOut = 0;
    airOut = 0;
    auto addOut = [&](const label c, const scalar ph, const scalar f)
    {
        waterOut[c] += mag(f);
        airOut[c] += mag(ph) - mag(f);
    };
    forAll(phiI, facei)
    {
        if (phiI[facei] != 0)
        {
            addOut
            (
                phiI[facei] > 0 ? own[facei] : nei[facei],
                phiI[facei], fluxI[facei]
            );
        }
    }
    forAll(phiS.boundaryField(), patchi)
    {
        const fvsPatchScalarField& php = phiS.boundaryField()[patchi];
        const labelUList& faceCells = mesh_.boundary()[patchi].faceCells();
        forAll(php, i)
        {
            if (php[i] > 0)
            {
                addOut(faceCells[i], php[i], flux.boundaryField()[patchi][i]);
            }
        }
    }

    // Scale factors of the outflows: what the cell holds over what leaves
    const scalarField& alpha = alpha1_.primitiveField();
    const scalarField& V = mesh_.V();
    const scalar deltaT = mesh_.time().deltaTValue();
    scalarField waterFactor(alpha.size(), 1), airFactor(alpha.size(), 1);
    bool limited = false;
    forAll(alpha, c)
    {
        const scalar rate = V[c]/deltaT;  // the cell's volume as a rate
        const scalar water = max(alpha[c], scalar(0))*rate;
        const scalar air = max(1 - alpha[c], scalar(0))*rate;
        if (waterOut[c] > water)
        {
            waterFactor[c] = water/waterOut[c];
            limited = true;
        }
        else if (airOut[c] > air)
        {
            airFactor[c] = air/airOut[c];
            limited = true;
        }
    }
    if (!returnReduce(limited, orOp<bool>()))
    {
        return;  // the common case: no cell gives more than it has
    }

    // As fields, to see the factors of the cells across coupled patches
    const wordList types(reconstructionPatchTypes(alpha1_));
    volScalarField waterScale
    (
        IOobject("CULtangentWaterScale", mesh_.time().timeName(), mesh_),
        mesh_, dimensionedScalar("one", dimless, 1.0), types
    );
    volScalarField airScale
    (
        IOobject("CULtangentAirScale", mesh_.time().timeName(), mesh_),
        mesh_, dimensionedScalar("one", dimless, 1.0), types
    );
    waterScale.primitiveFieldRef() = waterFactor;
    airScale.primitiveFieldRef() = airFactor;
    waterScale.correctBoundaryConditions();
    airScale.correctBoundaryConditions();

    auto scaled = [](const scalar ph, const scalar f, const scalar sw, const scalar sa)
    {
        if (sw < 1)
        {
            return f*sw;
        }
        return sa < 1 ? ph - (ph - f)*sa : f;
    };
    forAll(phiI, facei)
    {
        if (phiI[facei] != 0)
        {
            const label c = phiI[facei] > 0 ? own[facei] : nei[facei];
            fluxI[facei] =
                scaled(phiI[facei], fluxI[facei], waterScale[c], airScale[c]);
        }
    }
    forAll(phiS.boundaryField(), patchi)
    {
        const fvsPatchScalarField& php = phiS.boundaryField()[patchi];
        if (php.empty())
        {
            continue;
        }
        fvsPatchScalarField& fp = flux.boundaryFieldRef()[patchi];
        const labelUList& faceCells = mesh_.boundary()[patchi].faceCells();
        const bool coupled = waterScale.boundaryField()[patchi].coupled();
        const scalarField sw
        (
            coupled
          ? waterScale.boundaryField()[patchi].patchNeighbourField()
          : tmp<scalarField>::New(php.size(), scalar(1))
        );
        const scalarField sa
        (
            coupled
          ? airScale.boundaryField()[patchi].patchNeighbourField()
          : tmp<scalarField>::New(php.size(), scalar(1))
        );
        forAll(php, i)
        {
            if (php[i] > 0)
            {
                const label c = faceCells[i];
                fp[i] = scaled(php[i], fp[i], waterScale[c], airScale[c]);
            }
            else if (php[i] < 0)
            {
                fp[i] = scaled(php[i], fp[i], sw[i], sa[i]);
            }
        }
    }
}


// ************************************************************************* //
