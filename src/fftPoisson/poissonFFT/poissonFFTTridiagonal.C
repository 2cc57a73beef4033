// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    poissonFFT: the tridiagonal solves in y of each Fourier mode
\*---------------------------------------------------------------------------*/

#include "poissonFFT.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    // Thomas algorithm on rows [j0, N) with constant off-diagonals c; the
    // row j0 - 1, if any, is a known zero
    template<class Type>
    void thomas
    (
        const Foam::label j0,
        const Foam::scalar c,
        const Foam::List<Foam::scalar>& diag,
        Foam::List<Foam::scalar>& work,
        Foam::List<Type>& rhs
    )
    {
        const Foam::label N = diag.size();
        Foam::scalar beta = diag[j0];
        rhs[j0] /= beta;
        for (Foam::label j = j0 + 1; j < N; ++j)
        {
            work[j] = c/beta;
            beta = diag[j] - c*work[j];
            rhs[j] = (rhs[j] - c*rhs[j - 1])/beta;
        }
        for (Foam::label j = N - 2; j >= j0; --j)
        {
            rhs[j] -= work[j + 1]*rhs[j + 1];
        }
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::poissonFFT::solveBlock
(
    complex* data,
    const label nLines,
    const scalar* lambda,
    const scalar cy,
    const scalarList& layerDiag,
    const bool meanModeFirst
) const
{
    const bool yPeriodic = grid_.periodic(vector::Y) && Ny_ > 1;

    // One line at a time: the singular mean mode, periodic y
    List<scalar> diag(Ny_), work(Ny_), z(Ny_);
    List<complex> r(Ny_);
    auto solveOne = [&](const label l, const bool meanMode)
    {
        for (label j = 0; j < Ny_; ++j)
        {
            r[j] = data[j*nLines + l];
            diag[j] = layerDiag[j] + lambda[l];
        }
        if (meanMode)
        {
            // Pure Laplacian, mean mode: remove the mean (compatibility),
            // fix x_0 = 0, then return the zero-mean solution
            complex mean(0);
            for (label j = 0; j < Ny_; ++j) mean += r[j];
            mean /= scalar(Ny_);
            for (label j = 0; j < Ny_; ++j) r[j] -= mean;
            if (Ny_ > 1)
            {
                thomas(1, cy, diag, work, r);
            }
            r[0] = 0;
            mean = 0;
            for (label j = 0; j < Ny_; ++j) mean += r[j];
            mean /= scalar(Ny_);
            for (label j = 0; j < Ny_; ++j) r[j] -= mean;
        }
        else
        {
            // Cyclic tridiagonal, Sherman-Morrison (corners cy)
            const scalar gamma = -diag[0];
            diag[0] -= gamma;
            diag[Ny_ - 1] -= cy*cy/gamma;
            thomas(0, cy, diag, work, r);
            for (label j = 0; j < Ny_; ++j) z[j] = 0;
            z[0] = gamma;
            z[Ny_ - 1] = cy;
            thomas(0, cy, diag, work, z);
            const complex fact =
                (r[0] + cy*r[Ny_ - 1]/gamma)/(1 + z[0] + cy*z[Ny_ - 1]/gamma);
            for (label j = 0; j < Ny_; ++j) r[j] -= fact*z[j];
        }
        for (label j = 0; j < Ny_; ++j)
        {
            data[j*nLines + l] = r[j];
        }
    };

    const label l0 = meanModeFirst ? 1 : 0;
    if (meanModeFirst)
    {
        solveOne(0, true);
    }
    if (yPeriodic)
    {
        for (label l = l0; l < nLines; ++l)
        {
            solveOne(l, false);
        }
        return;
    }

    // Thomas algorithm for all other lines at once: beta_ holds the
    // reciprocal pivots, work_ the eliminated upper band
    if (beta_.size() < nLines) beta_.setSize(nLines);
    if (work_.size() < nLines*Ny_) work_.setSize(nLines*Ny_);
    scalar* beta = beta_.data();
    for (label l = l0; l < nLines; ++l)
    {
        beta[l] = 1/(layerDiag[0] + lambda[l]);
        data[l] *= beta[l];
    }
    for (label j = 1; j < Ny_; ++j)
    {
        complex* dj = data + j*nLines;
        const complex* dm = dj - nLines;
        scalar* wj = work_.data() + j*nLines;
        const scalar d = layerDiag[j];
        for (label l = l0; l < nLines; ++l)
        {
            wj[l] = cy*beta[l];
            const scalar b = 1/(d + lambda[l] - cy*wj[l]);
            beta[l] = b;
            dj[l] = (dj[l] - cy*dm[l])*b;
        }
    }
    for (label j = Ny_ - 2; j >= 0; --j)
    {
        complex* dj = data + j*nLines;
        const complex* dp = dj + nLines;
        const scalar* wp = work_.data() + (j + 1)*nLines;
        for (label l = l0; l < nLines; ++l)
        {
            dj[l] -= wp[l]*dp[l];
        }
    }
}


void Foam::poissonFFT::planeEigenvalues(const vector& coeffs) const
{
    const scalar N = Nx_*Nz_;
    if (lambda_.size() < C1_ - C0_) lambda_.setSize(C1_ - C0_);
    for (label s = C0_; s < C1_; ++s)
    {
        lambda_[s - C0_] =
            N*(2*coeffs.x()*cosX_[s % Nxh_] + 2*coeffs.z()*cosZ_[s / Nxh_]);
    }
}


void Foam::poissonFFT::solveColumns
(
    const vector& coeffs,
    const scalarList& layerDiag,
    const bool singular
) const
{
    const label nc = C1_ - C0_;
    if (nc <= 0)
    {
        return;
    }

    // The x and z neighbours of a Fourier mode are the mode itself.  The
    // operator is scaled by the size Nx Nz of the unnormalised FFT pair,
    // so that the solve returns the normalised solution (exact for powers
    // of two; it saves a pass over the data)
    const scalar N = Nx_*Nz_;
    planeEigenvalues(coeffs);
    const scalarList diag(N*layerDiag);
    complex* col = Pstream::nProcs() > 1 ? columns_.data() : spectrum_.data();
    solveBlock
    (
        col, nc, lambda_.cdata(), N*coeffs.y(), diag, singular && C0_ == 0
    );
}


// ************************************************************************* //
