// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demCloud: reading and writing the state; the checks and the summary of
    a step
\*---------------------------------------------------------------------------*/

#include "demCloud.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

bool Foam::demCloud::readState()
{
    if (!files_.read(particles_, contactForcesRead_))
    {
        return false;
    }
    const scalarField& d = particles_.d();
    makeContactModel
    (
        returnReduce(d.size() ? max(d) : scalar(0), maxOp<scalar>())
    );
    return true;
}


void Foam::demCloud::report(const label nSub) const
{
    scalar overlap;
    const List<scalar> sums(diagnostics_.stepSums(overlap));
    check_.evolved
    (
        contact_->range(),
        mesh_.time().timeName(),
        sums[demDiagnostics::kinetic],
        sums[demDiagnostics::potential],
        overlap
    );
    diagnostics_.print(sums, overlap, nSub, contact_->range());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demCloud::writeState()
{
    // Wrapped into the domain, each particle on the processor owning its
    // centre; and the run goes on from a rebuild, as a restart does
    rebuild();

    // Owned centres lie in this processor's box
    const vectorField& x = particles_.x();
    labelList celli(x.size());
    forAll(x, i)
    {
        celli[i] = grid_.cellLabel(ghosts_.cellIjk(x[i]));
    }
    files_.write(particles_, celli);
}


void Foam::demCloud::write()
{
    if (mesh_.time().writeTime())
    {
        writeState();
    }
}


// ************************************************************************* //
