// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Application
    ibmKernelTest

Description
    Test of the immersed-boundary kernels (tests/unit/immersedBoundary): prints
    the discrete moments of each delta kernel over many positions, and on
    the case's spheres (constant/particlesProperties,
    constant/immersedBoundaryProperties) the adjointness of interpolation
    and spreading, the interpolation of a linear field, the momentum of the
    spread forces, and the interpolated velocity of every owned marker.
    The python test compares these with their exact values.

Usage
    \verbatim
    ibmKernelTest [-parallel]
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "immersedBoundary.H"
#include "demCloud.H"
#include "deltaKernel.H"
#include "clockTime.H"

// A smooth deterministic field of position (the same on every processor)
static Foam::vector field(const Foam::point& x)
{
    using std::sin; using std::cos;
    return Foam::vector
    (
        sin(1.3*x.x() + 0.7*x.y()) + cos(2.1*x.z()),
        cos(0.9*x.x()) * sin(1.7*x.y() + 0.4*x.z()),
        sin(0.5*x.x() + 1.1*x.y() + 1.9*x.z())
    );
}

int main(int argc, char *argv[])
{
    argList::addOption("repeat", "N", "time N interpolations and spreadings");
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    // Moments of the kernels
    for (const word name : {"roma3", "peskin4"})
    {
        dictionary d;
        d.add("kernel", name);
        autoPtr<deltaKernel> k(deltaKernel::New(d));
        scalar e0 = 0, e1 = 0, m2min = GREAT, m2max = -GREAT, eEven = 0;
        for (label n = 0; n < 1000; ++n)
        {
            const scalar s = 10*std::sin(1.0 + n)*std::sin(1.0 + n) + 0.123*n;
            label i0;
            scalar w[deltaKernel::maxWidth];
            k->weights(s, i0, w);
            scalar m0 = 0, m1 = 0, m2 = 0, even = 0;
            for (label a = 0; a < k->width(); ++a)
            {
                m0 += w[a];
                m1 += (i0 + a - s)*w[a];
                m2 += w[a]*w[a];
                even += ((i0 + a) % 2 == 0) ? w[a] : 0;
            }
            e0 = max(e0, mag(m0 - 1));
            e1 = max(e1, mag(m1));
            m2min = min(m2min, m2);
            m2max = max(m2max, m2);
            eEven = max(eEven, mag(even - 0.5));
        }
        Info<< "kernel " << name << " width " << k->width()
            << " sum " << e0 << " first " << e1 << " squaresMin " << m2min
            << " squaresMax " << m2max << " evenOdd " << eEven << endl;
    }

    // The case's spheres
    immersedBoundary ibm(mesh);
    demCloud cloud(mesh, ibm.cloudName());
    ibm.beginStep(cloud, runTime.deltaTValue());
    ibm.placeMarkers(0);
    const vectorField& X = ibm.markers();
    const scalarField& dV = ibm.markerVolumes();
    const scalar h3 = cmptProduct(cartesianGrid::New(mesh).spacing());

    // Adjointness: <I u, F>_dV = <u, S F>_h^3 (each marker counted by its
    // owner, each cell by its processor)
    const vectorField& C = mesh.C().primitiveField();
    vectorField u(C.size());
    forAll(C, i)
    {
        u[i] = field(C[i]);
    }
    vectorField F(X.size());
    forAll(X, l)
    {
        F[l] = field(1.7*X[l] + vector(0.3, 0.1, 0.2));
    }
    const vectorField Iu(ibm.interpolateMarkers(u));
    const vectorField Sf(ibm.spreadMarkers(F));
    scalar lhs = 0, rhs = h3*sum(u & Sf), momentum = 0;
    vector spreadSum = h3*sum(Sf), markerSum(Zero);
    (void)momentum;
    scalar linearErr = 0, linearMax = 0;
    const vector c0(0.3, -0.2, 0.5);
    const tensor grad(1.1, 0.2, -0.3, 0.4, -0.7, 0.25, 0.15, 0.6, 0.9);
    const vectorField uLin(c0 + (grad & C));
    const vectorField IuLin(ibm.interpolateMarkers(uLin));

    OFstream os
    (
        runTime.path()/("markers" + Foam::name(Pstream::myProcNo()) + ".dat")
    );
    os.precision(17);
    for (const immersedBoundary::body& b : ibm.bodies())
    {
        if (b.local < 0)
        {
            continue;
        }
        for (label m = 0; m < b.nMarkers; ++m)
        {
            const label l = b.start + m;
            lhs += dV[l]*(Iu[l] & F[l]);
            markerSum += dV[l]*F[l];
            const vector exact(c0 + (grad & X[l]));
            linearErr = max(linearErr, mag(IuLin[l] - exact));
            linearMax = max(linearMax, mag(exact));
            os  << b.id << ' ' << m << ' ' << Iu[l].x() << ' ' << Iu[l].y()
                << ' ' << Iu[l].z() << nl;
        }
    }
    reduce(lhs, sumOp<scalar>());
    reduce(rhs, sumOp<scalar>());
    reduce(spreadSum, sumOp<vector>());
    reduce(markerSum, sumOp<vector>());
    reduce(linearErr, maxOp<scalar>());
    reduce(linearMax, maxOp<scalar>());
    momentum = mag(spreadSum - markerSum)/mag(markerSum);

    Info<< "adjoint " << lhs << ' ' << rhs << nl
        << "momentum " << momentum << nl
        << "linear " << linearErr/linearMax << nl
        << "markers " << returnReduce(dV.size(), sumOp<label>()) << endl;

    // The best of N timings of one interpolation and one spreading
    const label nRepeat = args.getOrDefault<label>("repeat", 0);
    if (nRepeat > 0)
    {
        scalar tI = GREAT, tS = GREAT;
        for (label r = 0; r < nRepeat; ++r)
        {
            clockTime clock;
            const vectorField a(ibm.interpolateMarkers(u));
            tI = min(tI, clock.timeIncrement());
            const vectorField b(ibm.spreadMarkers(F));
            tS = min(tS, clock.timeIncrement());
        }
        Info<< "timing ns per marker: interpolation " << 1e9*tI/max(X.size(), 1)
            << " spreading " << 1e9*tS/max(X.size(), 1) << endl;
    }

    Info<< "End" << endl;
    return 0;
}
