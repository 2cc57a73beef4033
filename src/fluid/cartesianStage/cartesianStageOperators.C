// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    The stage operations of cartesianStage: one pass over the cells each
\*---------------------------------------------------------------------------*/

#include "cartesianStage.H"
#include "lowStorageRK3.H"
#include "emptyFvPatch.H"
#include "calculatedFvPatchField.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{
    // f(celli, h) over the runs of cells consecutive in cell order and in
    // the arrays: contiguous inner loops, which the compiler vectorises
    // (ivdep: cell-order outputs never alias the ghosted inputs)
    template<class Runs, class F>
    inline void forRuns(const Runs& runs, F f)
    {
        for (const auto& r : runs)
        {
            const Foam::label c0 = r.cell, h0 = r.index, n = r.size;
            #pragma GCC ivdep
            for (Foam::label i = 0; i < n; ++i)
            {
                f(c0 + i, h0 + i);
            }
        }
    }
}

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cartesianStage::faceFluxes()
{
    for (direction d = 0; d < 3; ++d)
    {
        if (grid_.empty(d))
        {
            continue;
        }
        const label s = stride_[d];
        const scalar a = 0.5*area_[d];
        const scalarField& u = U_[d];
        scalarField& f = flux_[d];
        forRuns(runs_, [&](const label celli, const label h)
        {
            f[h] = a*(u[h - s] + u[h]);
        });
        // The faces above the box
        for (const patchMap& pm : patches_)
        {
            if (pm.dir == d && pm.side == 1)
            {
                for (const label g : pm.ghost)
                {
                    f[g] = a*(u[g - s] + u[g]);
                }
            }
        }
    }
}


void Foam::cartesianStage::centralDifferences()
{
    for (direction d = 0; d < 3; ++d)
    {
        if (grid_.empty(d))
        {
            continue;
        }
        const label s = stride_[d];
        for (direction m = 0; m < 3; ++m)
        {
            const scalar* u = U_[m].cdata();
            scalar* D = D_[d][m].data();
            forRuns(runs_, [&](const label, const label h)
            {
                D[h] = u[h + s] - u[h - s];
            });
        }
    }

    // Across a wall the ghost is the cell itself: no correction on a wall
    // face, as Gauss cubic has none there
    bool coupled = false;
    for (const patchMap& pm : patches_)
    {
        if (grid_.empty(pm.dir))
        {
            continue;
        }
        coupled = coupled || pm.coupled;
        if (!pm.coupled)
        {
            const label inward = pm.side ? -stride_[pm.dir] : stride_[pm.dir];
            for (const label g : pm.ghost)
            {
                for (direction m = 0; m < 3; ++m)
                {
                    D_[pm.dir][m][g] = D_[pm.dir][m][g + inward];
                }
            }
        }
    }
    if (!coupled)
    {
        return;
    }

    // The coupled patches' ghosts: the nine differences of the cells next
    // to them, (d, m) in tensor component 3 d + m, exchanged in one pass by
    // OpenFOAM's patch types (processor patches communicate)
    if (!differences_.valid())
    {
        wordList types(mesh_.boundary().size());
        forAll(mesh_.boundary(), patchi)
        {
            const fvPatch& pp = mesh_.boundary()[patchi];
            types[patchi] =
                pp.coupled() || isA<emptyFvPatch>(pp)
              ? word(pp.type())
              : word(calculatedFvPatchField<tensor>::typeName);
        }
        differences_.reset
        (
            new volTensorField
            (
                IOobject
                (
                    "centralDifferences",
                    mesh_.time().timeName(),
                    mesh_,
                    IOobject::NO_READ,
                    IOobject::NO_WRITE,
                    false
                ),
                mesh_,
                dimensionedTensor(dimVelocity, Zero),
                types
            )
        );
    }
    volTensorField& Dt = differences_();
    tensorField& t = Dt.primitiveFieldRef();
    for (const patchMap& pm : patches_)
    {
        if (pm.coupled && !grid_.empty(pm.dir))
        {
            const labelUList& cells = mesh_.boundary()[pm.patchi].faceCells();
            for (const label celli : cells)
            {
                const label h = arrayIndex_[celli];
                for (direction m = 0; m < 3; ++m)
                {
                    t[celli][3*pm.dir + m] = D_[pm.dir][m][h];
                }
            }
        }
    }
    Dt.correctBoundaryConditions();
    for (const patchMap& pm : patches_)
    {
        if (pm.coupled && !grid_.empty(pm.dir))
        {
            const tensorField g
            (
                Dt.boundaryField()[pm.patchi].patchNeighbourField()
            );
            forAll(g, i)
            {
                for (direction m = 0; m < 3; ++m)
                {
                    D_[pm.dir][m][pm.ghost[i]] = g[i][3*pm.dir + m];
                }
            }
        }
    }
}


template<class Type>
bool Foam::cartesianStage::wallCoeffs
(
    const GeometricField<Type, fvPatchField, volMesh>& f,
    const direction cmpt,
    const scalar c,
    scalarList& layerDiag,
    scalarField& source
) const
{
    // gradientInternalCoeffs per side (0 below, 1 above): must be uniform
    FixedList<scalar, 2> lo(GREAT), hi(-GREAT);
    const scalar ry = rh_[vector::Y];
    for (const patchMap& pm : patches_)
    {
        if (pm.coupled)
        {
            continue;
        }
        const fvPatchField<Type>& pf = f.boundaryField()[pm.patchi];
        const scalarField gic(pf.gradientInternalCoeffs()().component(cmpt));
        const scalarField gbc(pf.gradientBoundaryCoeffs()().component(cmpt));
        lo[pm.side] = min(lo[pm.side], min(gic));
        hi[pm.side] = max(hi[pm.side], max(gic));
        const labelUList& cells = pf.patch().faceCells();
        forAll(cells, i)
        {
            source[cells[i]] += c*gbc[i]*ry;
        }
    }
    const label Ny = layerDiag.size();
    bool implicitWall = false;
    for (label side = 0; side < 2; ++side)
    {
        reduce(lo[side], minOp<scalar>());
        reduce(hi[side], maxOp<scalar>());
        if (hi[side] < lo[side])
        {
            continue;   // periodic in y
        }
        if (hi[side] - lo[side] > 1e-10*max(mag(hi[side]), mag(lo[side])))
        {
            FatalErrorInFunction
                << "The boundary conditions of " << f.name() << " on the "
                << (side ? "upper" : "lower") << " y boundary do not give"
                << " one implicit coefficient for all faces (from " << lo[side]
                << " to " << hi[side] << "). fvSolution RK3 'operators"
                << " cartesian' needs uniform wall conditions; use 'operators"
                << " generic'." << exit(FatalError);
        }
        // The missing interior neighbour, then the boundary face
        layerDiag[side ? Ny - 1 : 0] += -c*rh2_[vector::Y] - c*lo[side]*ry;
        implicitWall = implicitWall || lo[side] != 0;
    }
    return implicitWall;
}


Foam::scalar Foam::cartesianStage::divergence(const scalar dtk)
{
    // div/dtk into div_ (the Poisson source; after a projection, dtk = 0,
    // div itself: the source is used up); the max over each row in a
    // second, cached loop (a max reduction does not vectorise)
    const scalar rV = 1/cmptProduct(grid_.spacing());
    const scalar q = dtk > 0 ? dtk : 1;
    const label sx = stride_[0], sy = stride_[1], sz = stride_[2];
    const scalar* fx = flux_[0].cdata();
    const scalar* fy = flux_[1].cdata();
    const scalar* fz = flux_[2].cdata();
    scalar maxDiv = 0;
    for (const cellRun& r : runs_)
    {
        scalar* d = div_.data() + r.cell;
        const label h0 = r.index;
        #pragma GCC ivdep
        for (label i = 0; i < r.size; ++i)
        {
            const label h = h0 + i;
            d[i] =
                (fx[h + sx] - fx[h] + fy[h + sy] - fy[h] + fz[h + sz] - fz[h])
               *rV/q;
        }
        for (label i = 0; i < r.size; ++i)
        {
            maxDiv = max(maxDiv, mag(d[i]));
        }
    }
    return returnReduce(maxDiv*q, maxOp<scalar>());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cartesianStage::explicitTerms
(
    const volVectorField& U,
    const surfaceScalarField& phi,
    const vector& gradP,
    const scalar nu,
    const label stage,
    const scalar dt,
    const bool crankNicolson
)
{
    if (!current_)
    {
        gather(U);
        gatherFlux(phi);
    }

    const scalar gamma = lowStorageRK3::gamma[stage];
    const scalar zeta = lowStorageRK3::zeta[stage];
    const scalar alpha = lowStorageRK3::alpha[stage];
    const scalar rV = 0.5/cmptProduct(grid_.spacing());
    const scalar rdt = 1/dt;
    // Branch-free (vectorised) forms of the two schemes, the same sums:
    // R = nu lap - conv (explicit) or -conv; the right-hand side is
    // u/dt + alpha nu lap + explicit part (Crank-Nicolson) or
    // u + dt explicit part, u* itself (explicit)
    const scalar nuR = crankNicolson ? 0 : nu;
    const scalar cU = crankNicolson ? rdt : 1;
    const scalar cL = crankNicolson ? alpha*nu : 0;
    const scalar cE = crankNicolson ? 1 : dt;
    const label sx = stride_[0], sy = stride_[1], sz = stride_[2];
    const scalar* fx = flux_[0].cdata();
    const scalar* fy = flux_[1].cdata();
    const scalar* fz = flux_[2].cdata();
    const scalar rx2 = rh2_[0], ry2 = rh2_[1], rz2 = rh2_[2];

    const vector source(2*alpha*gradP);
    const scalar* u[3] = {U_[0].cdata(), U_[1].cdata(), U_[2].cdata()};
    scalar* Rold[3] = {Rold_[0].data(), Rold_[1].data(), Rold_[2].data()};
    scalar* rhs[3] = {rhs_[0].data(), rhs_[1].data(), rhs_[2].data()};

    // Either scheme's closing of a cell: the Laplacian, R, its history and
    // the right-hand side (inlined into both loops)
    const auto close = [=]
    (
        const scalar* um,
        const label h,
        const scalar conv,
        scalar* Roldm,
        scalar* rhsm,
        const label celli,
        const scalar sourcem
    )
    {
        const scalar uc = um[h];
        const scalar lap =
            (um[h + sx] - 2*uc + um[h - sx])*rx2
          + (um[h + sy] - 2*uc + um[h - sy])*ry2
          + (um[h + sz] - 2*uc + um[h - sz])*rz2;

        const scalar R = nuR*lap - conv;
        const scalar explicitPart = gamma*R + zeta*Roldm[celli] + sourcem;
        Roldm[celli] = R;
        rhsm[celli] = cU*uc + cL*lap + cE*explicitPart;
    };

    if (convection_)
    {
        centralDifferences();
        // Twice the face value: u_P + u_N + c (D_P - D_N)
        const scalar c = convection_ == 1 ? 0.125 : 1.0/6.0;
        const scalar* D[3][3];
        for (direction d = 0; d < 3; ++d)
        {
            for (direction m = 0; m < 3; ++m)
            {
                D[d][m] = D_[d][m].cdata();
            }
        }
        // One component per pass: a pass over all three follows about
        // thirty arrays at once, more streams than the prefetchers track
        for (direction m = 0; m < 3; ++m)
        {
            const scalar* um = u[m];
            const scalar* Dx = D[0][m];
            const scalar* Dy = D[1][m];
            const scalar* Dz = D[2][m];
            scalar* Roldm = Rold[m];
            scalar* rhsm = rhs[m];
            const scalar sourcem = source[m];
            forRuns(runs_, [&](const label celli, const label h)
            {
                const scalar uc = um[h];
                const scalar conv =
                (
                    fx[h + sx]*(uc + um[h + sx] + c*(Dx[h] - Dx[h + sx]))
                  - fx[h]*(um[h - sx] + uc + c*(Dx[h - sx] - Dx[h]))
                  + fy[h + sy]*(uc + um[h + sy] + c*(Dy[h] - Dy[h + sy]))
                  - fy[h]*(um[h - sy] + uc + c*(Dy[h - sy] - Dy[h]))
                  + fz[h + sz]*(uc + um[h + sz] + c*(Dz[h] - Dz[h + sz]))
                  - fz[h]*(um[h - sz] + uc + c*(Dz[h - sz] - Dz[h]))
                )*rV;
                close(um, h, conv, Roldm, rhsm, celli, sourcem);
            });
        }
        return;
    }
    // The three components in one pass: the fluxes are read once
    forRuns(runs_, [&](const label celli, const label h)
    {
        const scalar fxp = fx[h + sx], fxm = fx[h];
        const scalar fyp = fy[h + sy], fym = fy[h];
        const scalar fzp = fz[h + sz], fzm = fz[h];
        // Unrolled, so that GCC still vectorises the cell loop around it
        #pragma GCC unroll 3
        for (direction m = 0; m < 3; ++m)
        {
            const scalar* um = u[m];
            const scalar uc = um[h];
            const scalar conv =
            (
                fxp*(uc + um[h + sx]) - fxm*(um[h - sx] + uc)
              + fyp*(uc + um[h + sy]) - fym*(um[h - sy] + uc)
              + fzp*(uc + um[h + sz]) - fzm*(um[h - sz] + uc)
            )*rV;
            close(um, h, conv, Rold[m], rhs[m], celli, source[m]);
        }
    });
}


void Foam::cartesianStage::predictor
(
    const volScalarField& p,
    const scalar nu,
    const label stage,
    const scalar dt,
    const bool crankNicolson,
    vectorField& uTilde
)
{
    const scalar alpha = lowStorageRK3::alpha[stage];
    gather(p);
    uTilde.setSize(mesh_.nCells());

    // Crank-Nicolson: rhs = u/dt + alpha nu lap(u) + explicit part, so
    // u~ = dt (rhs + alpha nu lap(u)); explicit: rhs is u + dt explicit part
    const scalar cLap = crankNicolson ? alpha*nu*dt : 0;
    const scalar cRhs = crankNicolson ? dt : 1;
    for (direction m = 0; m < 3; ++m)
    {
        const scalarField& u = U_[m];
        const scalarField& rhs = rhs_[m];
        const label s = stride_[m];
        const scalar g = alpha*dt*rh_[m];
        const label sx = stride_[0], sy = stride_[1], sz = stride_[2];
        forRuns(runs_, [&](const label celli, const label h)
        {
            const scalar uc = u[h];
            const scalar lap =
                (u[h + sx] - 2*uc + u[h - sx])*rh2_[0]
              + (u[h + sy] - 2*uc + u[h - sy])*rh2_[1]
              + (u[h + sz] - 2*uc + u[h - sz])*rh2_[2];
            uTilde[celli][m] =
                cRhs*rhs[celli] + cLap*lap - g*(s_[h + s] - s_[h - s]);
        });
    }
}


void Foam::cartesianStage::solveMomentum
(
    volVectorField& U,
    const volScalarField& p,
    const volVectorField& fIbm,
    const bool forced,
    const scalar nu,
    const label stage,
    const scalar dt,
    const bool crankNicolson
)
{
    const scalar alpha = lowStorageRK3::alpha[stage];
    const scalar c = alpha*nu;
    gather(p);

    vectorField& Ui = U.primitiveFieldRef();
    const vectorField& fI = fIbm.primitiveField();
    if (crankNicolson)
    {
        scalarField x(mesh_.nCells());
        for (direction m = 0; m < 3; ++m)
        {
            scalarField& rhs = rhs_[m];
            if (forced)
            {
                forAll(rhs, celli)
                {
                    rhs[celli] += fI[celli][m];
                }
            }

            // (1/dt - c lap) u = rhs, the wall rows from U's patches
            scalarList layerDiag
            (
                fft_.nLayers(), 1/dt + 2*c*(rh2_[0] + rh2_[1] + rh2_[2])
            );
            wallCoeffs(U, m, c, layerDiag, rhs);
            fft_.solve(-c*rh2_, layerDiag, false, rhs, x);

            // -2 alpha dt grad(p), central: Gauss linear on this grid
            const label s = stride_[m];
            const scalar g = alpha*dt*rh_[m];
            forRuns(runs_, [&](const label celli, const label h)
            {
                Ui[celli][m] = x[celli] - g*(s_[h + s] - s_[h - s]);
            });
        }
    }
    else
    {
        // u* = rhs + dt f - 2 alpha dt grad(p), the components in one pass
        // (without forcing f is not read)
        const vector g(alpha*dt*rh_);
        const label sx = stride_[0], sy = stride_[1], sz = stride_[2];
        const scalar* r0 = rhs_[0].cdata();
        const scalar* r1 = rhs_[1].cdata();
        const scalar* r2 = rhs_[2].cdata();
        const scalar* s = s_.cdata();
        if (forced)
        {
            forRuns(runs_, [&](const label celli, const label h)
            {
                const vector& f = fI[celli];
                vector& u = Ui[celli];
                u.x() = (r0[celli] + dt*f.x()) - g.x()*(s[h + sx] - s[h - sx]);
                u.y() = (r1[celli] + dt*f.y()) - g.y()*(s[h + sy] - s[h - sy]);
                u.z() = (r2[celli] + dt*f.z()) - g.z()*(s[h + sz] - s[h - sz]);
            });
        }
        else
        {
            forRuns(runs_, [&](const label celli, const label h)
            {
                vector& u = Ui[celli];
                u.x() = r0[celli] - g.x()*(s[h + sx] - s[h - sx]);
                u.y() = r1[celli] - g.y()*(s[h + sy] - s[h - sy]);
                u.z() = r2[celli] - g.z()*(s[h + sz] - s[h - sz]);
            });
        }
    }
    U.correctBoundaryConditions();
}


void Foam::cartesianStage::fluxAndDivergence
(
    const volVectorField& U,
    const scalar dtk
)
{
    gather(U);
    faceFluxes();
    maxDivBefore_ = divergence(dtk);
}


void Foam::cartesianStage::solvePressure
(
    volScalarField& psi,
    const label refCell
)
{
    // lap(psi) = div: c = -1 in the convention of wallCoeffs
    scalarList layerDiag(fft_.nLayers(), -2*(rh2_[0] + rh2_[1] + rh2_[2]));
    // Zero-gradient (or periodic) everywhere: singular, fixed by refCell
    const bool singular = !wallCoeffs(psi, 0, -1, layerDiag, div_);

    scalarField& x = psi.primitiveFieldRef();
    fft_.solve(rh2_, layerDiag, singular, div_, x);

    if (singular)
    {
        scalar xRef = refCell >= 0 ? x[refCell] : 0;
        reduce(xRef, sumOp<scalar>());
        x -= xRef;
    }
    psi.correctBoundaryConditions();
}


void Foam::cartesianStage::correct
(
    volVectorField& U,
    volScalarField& p,
    volScalarField& psi,
    surfaceScalarField& phi,
    const scalar dtk,
    const bool updatePhi
)
{
    gather(psi);

    // Face fluxes: phi* - dtk |Sf| snGrad(psi), the three directions in one
    // pass (an empty direction has a = 0: its flux is left as it is)
    const label sx = stride_[0], sy = stride_[1], sz = stride_[2];
    const vector a
    (
        dtk*area_[0]*rh_[0], dtk*area_[1]*rh_[1], dtk*area_[2]*rh_[2]
    );
    scalar* fx = flux_[0].data();
    scalar* fy = flux_[1].data();
    scalar* fz = flux_[2].data();
    const scalar* s = s_.cdata();
    forRuns(runs_, [&](const label celli, const label h)
    {
        const scalar sc = s[h];
        fx[h] -= a.x()*(sc - s[h - sx]);
        fy[h] -= a.y()*(sc - s[h - sy]);
        fz[h] -= a.z()*(sc - s[h - sz]);
    });
    for (direction d = 0; d < 3; ++d)
    {
        // The faces above the box
        const label st = stride_[d];
        scalarField& f = flux_[d];
        for (const patchMap& pm : patches_)
        {
            if (pm.dir == d && pm.side == 1)
            {
                for (const label g : pm.ghost)
                {
                    f[g] -= a[d]*(s_[g] - s_[g - st]);
                }
            }
        }
    }
    if (updatePhi)
    {
        scatterFlux(phi);
    }

    // Cells: - dtk grad(psi), central; the ghosted copy too
    vectorField& Ui = U.primitiveFieldRef();
    const vector g(0.5*dtk*rh_);
    forRuns(runs_, [&](const label celli, const label h)
    {
        vector& u = Ui[celli];
        u -= vector
        (
            g.x()*(s_[h + sx] - s_[h - sx]),
            g.y()*(s_[h + sy] - s_[h - sy]),
            g.z()*(s_[h + sz] - s_[h - sz])
        );
        U_[0][h] = u.x();
        U_[1][h] = u.y();
        U_[2][h] = u.z();
    });
    U.correctBoundaryConditions();
    gatherGhosts(U);
    current_ = true;

    p.primitiveFieldRef() += psi.primitiveField();
    p.correctBoundaryConditions();
}


Foam::scalar Foam::cartesianStage::maxDivAfter()
{
    return divergence(0);
}


// ************************************************************************* //
