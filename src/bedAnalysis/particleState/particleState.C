// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    particleState: a written demCloud state, gathered on every processor
\*---------------------------------------------------------------------------*/

#include "particleState.H"
#include "IOField.H"
#include "cloud.H"
#include "labelField.H"
#include "ListListOps.H"
#include "SortableList.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    IOobject fieldIO(const fvMesh& mesh, const word& cloudName, const word& f)
    {
        return IOobject
        (
            f,
            mesh.time().timeName(),
            cloud::prefix/cloudName,
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        );
    }

    //- This processor's values of field f, gathered from all processors
    template<class T>
    List<T> gathered(const fvMesh& mesh, const word& cloudName, const word& f)
    {
        IOobject io(fieldIO(mesh, cloudName, f));
        const bool here = io.typeHeaderOk<IOField<T>>(true);
        if (!returnReduce(here, orOp<bool>()))
        {
            FatalErrorInFunction
                << "The particle state " << io.path() << " of cloud "
                << cloudName << " lacks the field " << f << exit(FatalError);
        }
        List<List<T>> all(Pstream::nProcs());
        all[Pstream::myProcNo()] = IOField<T>(io, here);
        Pstream::gatherList(all);
        Pstream::scatterList(all);
        return ListListOps::combine<List<T>>(all, accessOp<List<T>>());
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particleState::particleState(const fvMesh& mesh, const word& cloudName)
{
    if (!found(mesh, cloudName))
    {
        FatalErrorInFunction
            << "No particle state of cloud " << cloudName << " at time "
            << mesh.time().timeName() << " ("
            << fieldIO(mesh, cloudName, "centre").objectPath() << "): the"
            << " bed analysis reads the written state, so execute it at"
            << " write times (executeControl writeTime) or over written"
            << " times (postProcess)" << exit(FatalError);
    }
    const List<vector> x(gathered<vector>(mesh, cloudName, "centre"));
    const List<scalar> d(gathered<scalar>(mesh, cloudName, "d"));
    const List<vector> U(gathered<vector>(mesh, cloudName, "U"));
    const List<label> id(gathered<label>(mesh, cloudName, "id"));
    if (d.size() != x.size() || U.size() != x.size() || id.size() != x.size())
    {
        FatalErrorInFunction
            << "The fields of cloud " << cloudName << " at time "
            << mesh.time().timeName() << " differ in size" << exit(FatalError);
    }

    SortableList<label> order(id);
    for (label i = 1; i < order.size(); ++i)
    {
        if (order[i] == order[i - 1])
        {
            FatalErrorInFunction
                << "Particle id " << order[i] << " occurs twice in the state"
                << " of cloud " << cloudName << " at time "
                << mesh.time().timeName() << exit(FatalError);
        }
    }
    x_.setSize(x.size());
    d_.setSize(x.size());
    U_.setSize(x.size());
    forAll(order, i)
    {
        const label j = order.indices()[i];
        x_[i] = x[j];
        d_[i] = d[j];
        U_[i] = U[j];
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::particleState::found(const fvMesh& mesh, const word& cloudName)
{
    IOobject io(fieldIO(mesh, cloudName, "centre"));
    return returnReduce
    (
        io.typeHeaderOk<IOField<vector>>(true), orOp<bool>()
    );
}


// ************************************************************************* //
