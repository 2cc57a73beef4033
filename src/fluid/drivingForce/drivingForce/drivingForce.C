// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    drivingForce: uniform body force driving a periodic channel
\*---------------------------------------------------------------------------*/

#include "drivingForce.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(drivingForce, 0);
    defineRunTimeSelectionTable(drivingForce, dictionary);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::vector Foam::drivingForce::bulkVelocity(const volVectorField& U) const
{
    // One pass without temporaries (called at every stage): the sum of
    // gSum(V*U) in the same order
    const scalarField& V = mesh_.V();
    const vectorField& u = U.primitiveField();
    vector sum(Zero);
    forAll(u, celli)
    {
        sum += V[celli]*u[celli];
    }
    reduce(sum, sumOp<vector>());
    return sum/volume_;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::drivingForce::drivingForce(const fvMesh& mesh, const dictionary& dict)
:
    mesh_(mesh),
    volume_(gSum(mesh.V())),
    coeffs_(dict.subDict(dict.get<word>("type") + "Coeffs")),
    gradP_(Zero),
    stepImpulse_(Zero),
    stepTime_(0),
    file_
    (
        mesh.time(),
        "drivingForce",
        "drivingForce",
        "Time  gradPx gradPy gradPz (step average, m/s^2)"
        "  Ubulkx Ubulky Ubulkz (m/s)"
    )
{
    // State saved at the start time by an earlier run
    IOdictionary state
    (
        IOobject
        (
            "drivingForceProperties",
            mesh.time().timeName(),
            "uniform",
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        )
    );
    if (state.found("gradP"))
    {
        gradP_ = state.get<vector>("gradP");
        Info<< "drivingForce: restarting with gradP " << gradP_ << endl;
    }

}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::drivingForce::correct(volVectorField& U, const scalar stageDt)
{
    stepImpulse_ += stageDt*gradP_;
    stepTime_ += stageDt;
}


void Foam::drivingForce::write(const volVectorField& U)
{
    const vector mean(stepTime_ > 0 ? stepImpulse_/stepTime_ : gradP_);
    const vector Ub(bulkVelocity(U));
    stepImpulse_ = Zero;
    stepTime_ = 0;

    Info<< "drivingForce: gradP " << mean << " Ubulk " << Ub << endl;

    const scalar t = mesh_.time().value();
    if (file_.isNew(t))
    {
        file_.write
        (
            t,
            scalarList({mean.x(), mean.y(), mean.z(), Ub.x(), Ub.y(), Ub.z()})
        );
    }

    if (mesh_.time().writeTime())
    {
        IOdictionary state
        (
            IOobject
            (
                "drivingForceProperties",
                mesh_.time().timeName(),
                "uniform",
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            )
        );
        // gradP continues a restart; the step average is what the step
        // applied (the row above), for a momentum balance at this time
        state.add("gradP", gradP_);
        state.add("gradPStepAverage", mean);
        state.regIOobject::write();
    }
}


// ************************************************************************* //
