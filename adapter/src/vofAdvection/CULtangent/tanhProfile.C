/*---------------------------------------------------------------------------*\
    Ekijoka: run-time selectable volume-fraction advection
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "tanhProfile.H"
#include "error.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace
{
    // ln cosh x without overflow, |x| + ln(1 + e^-2|x|) - ln 2, and (with
    // tanhX) tanh x from the same exponential
    inline Foam::scalar logCosh(const Foam::scalar x, Foam::scalar* tanhX)
    {
        static const Foam::scalar ln2 = Foam::log(2.0);
        const Foam::scalar a = Foam::mag(x);
        const Foam::scalar e = Foam::exp(-2*a);
        if (tanhX)
        {
            *tanhX = (x < 0 ? -1 : 1)*(1 - e)/(1 + e);
        }
        return a + std::log1p(e) - ln2;
    }

    // Integral of 1/2 (1 + tanh(a t + B)) over t0 <= t <= t0 + L, given
    // u = a t0 + B, and (with dB) its derivative in B; stable as a -> 0
    // (the profile nearly constant along t)
    inline Foam::scalar lineIntegral
    (
        const Foam::scalar a,
        const Foam::scalar u,
        const Foam::scalar L,
        Foam::scalar* dB
    )
    {
        using namespace Foam;
        const scalar delta = a*L;
        if (mag(delta) > 1)
        {
            scalar tUp = 0, tDown = 0;
            const scalar diff =
                logCosh(u + delta, dB ? &tUp : nullptr)
              - logCosh(u, dB ? &tDown : nullptr);
            if (dB)
            {
                *dB = (tUp - tDown)/(2*a);
            }
            return 0.5*L + diff/(2*a);
        }
        // ln cosh(u + delta) - ln cosh(u) = ln(cosh delta + tanh u sinh delta)
        const scalar sinhD = Foam::sinh(delta);
        const scalar sh = Foam::sinh(0.5*delta);
        const scalar diff = std::log1p(2*sh*sh + Foam::tanh(u)*sinhD);
        if (dB)
        {
            const scalar sinhc = delta == 0 ? 1 : sinhD/delta;
            *dB = 0.5*L*sinhc/(Foam::cosh(u + delta)*Foam::cosh(u));
        }
        return delta == 0
          ? 0.5*L*(1 + Foam::tanh(u))
          : 0.5*L + 0.5*L*diff/delta;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::tanhProfile::tanhProfile
(
    const Vector<label>& solutionD,
    const scalar beta,
    const label nGauss
)
:
    dirs_(direction(0)),
    nDirs_(0),
    beta_(beta),
    x_(Zero),
    w_(Zero),
    nGauss_(nGauss)
{
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solutionD[d] == 1)
        {
            dirs_[nDirs_++] = d;
        }
    }

    // Gauss-Legendre on [0, 1]
    switch (nGauss_)
    {
        case 1:
            x_[0] = 0.5;
            w_[0] = 1;
            break;
        case 2:
            x_[0] = 0.5 - 0.5/Foam::sqrt(3.0);
            x_[1] = 0.5 + 0.5/Foam::sqrt(3.0);
            w_[0] = w_[1] = 0.5;
            break;
        case 3:
            x_[0] = 0.5 - 0.5*Foam::sqrt(0.6);
            x_[1] = 0.5;
            x_[2] = 0.5 + 0.5*Foam::sqrt(0.6);
            w_[0] = w_[2] = 5.0/18;
            w_[1] = 8.0/18;
            break;
        default:
            FatalErrorInFunction
                << "nGauss " << nGauss_ << " not in 1..3" << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::tanhProfile::integral
(
    const vector& n,
    const scalar d,
    const vector& lo,
    const vector& hi,
    scalar* dIdd
) const
{
    // k: the direction of the largest |n_k| (analytic), the first of a tie
    // to 1e-9 (a diagonal normal gets the same rule whatever its round-off);
    // j1, j2: the others, by quadrature
    label kk = 0;
    for (label i = 1; i < nDirs_; ++i)
    {
        if (mag(n[dirs_[i]]) > (1 + 1e-9)*mag(n[dirs_[kk]]))
        {
            kk = i;
        }
    }
    const direction k = dirs_[kk];
    FixedList<direction, 2> others(direction(0));
    label nOthers = 0;
    for (label i = 0; i < nDirs_; ++i)
    {
        if (i != kk)
        {
            others[nOthers++] = dirs_[i];
        }
    }

    const scalar a = beta_*n[k];
    const scalar base = beta_*(d - 0.5*n[k]) + a*lo[k];
    const scalar lenK = hi[k] - lo[k];
    scalar area = 1;
    for (label i = 0; i < nOthers; ++i)
    {
        area *= hi[others[i]] - lo[others[i]];
    }

    // Quadrature over the other directions (1 or nGauss^(D-1) points)
    const label nq1 = nOthers > 0 ? nGauss_ : 1;
    const label nq2 = nOthers > 1 ? nGauss_ : 1;
    scalar sum = 0, dSum = 0;
    for (label q1 = 0; q1 < nq1; ++q1)
    {
        for (label q2 = 0; q2 < nq2; ++q2)
        {
            scalar u = base;
            scalar w = 1;
            if (nOthers > 0)
            {
                const direction j = others[0];
                u += beta_*n[j]*(lo[j] + (hi[j] - lo[j])*x_[q1] - 0.5);
                w *= w_[q1];
            }
            if (nOthers > 1)
            {
                const direction j = others[1];
                u += beta_*n[j]*(lo[j] + (hi[j] - lo[j])*x_[q2] - 0.5);
                w *= w_[q2];
            }
            scalar dB = 0;
            sum += w*lineIntegral(a, u, lenK, dIdd ? &dB : nullptr);
            dSum += w*dB;
        }
    }

    if (dIdd)
    {
        *dIdd = beta_*dSum*area;
    }
    return sum*area;
}


Foam::scalar Foam::tanhProfile::offset
(
    const vector& n,
    const scalar alpha
) const
{
    const vector lo(Zero), hi(vector::one);

    // H > 1 - 2e-17 (< 2e-17) everywhere beyond these: a bracket for any
    // 0 < alpha < 1 that a double can tell from 0 and 1
    scalar sumN = 0;
    for (label i = 0; i < nDirs_; ++i)
    {
        sumN += mag(n[dirs_[i]]);
    }
    scalar dLo = -(0.5*sumN + 20/beta_), dHi = -dLo;

    // Start from the exact d of the 1-D profile along the largest |n_k|
    // (Xiao's x~, METHODS.md section 2, with slope b = beta |n_k|): Newton
    // then takes a few steps instead of a bisection from d = 0
    direction k = dirs_[0];
    for (label i = 1; i < nDirs_; ++i)
    {
        if (mag(n[dirs_[i]]) > mag(n[k]))
        {
            k = dirs_[i];
        }
    }
    const scalar gamma = n[k] < 0 ? -1 : 1;
    const scalar b = beta_*mag(n[k]);
    const scalar sAlpha = gamma*(2*alpha - 1);
    const scalar xTilde =
    (
        b*(1 - sAlpha)
      + Foam::log(-std::expm1(b*(sAlpha - 1)))
      - Foam::log(-std::expm1(-b*(1 + sAlpha)))
    )/(2*b);
    scalar d = gamma*mag(n[k])*(0.5 - xTilde);
    if (!(d > dLo && d < dHi))
    {
        d = 0;
    }
    for (label iter = 0; iter < 100; ++iter)
    {
        scalar slope = 0;
        const scalar err = integral(n, d, lo, hi, &slope) - alpha;
        if (mag(err) <= 1e-15)
        {
            break;
        }
        (err < 0 ? dLo : dHi) = d;
        const scalar next = slope > 0 ? d - err/slope : dLo - 1;
        d = (next > dLo && next < dHi) ? next : 0.5*(dLo + dHi);
        if (dHi - dLo < 1e-15)
        {
            break;
        }
    }
    return d;
}


// ************************************************************************* //
