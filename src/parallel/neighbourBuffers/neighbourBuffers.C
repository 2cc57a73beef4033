// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbourBuffers.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::neighbourBuffers::neighbourBuffers
(
    const neighbourExchange& exchange,
    const bool anyProcessor
)
:
    exchange_(exchange),
    anyProcessor_(anyProcessor),
    out_(Pstream::nProcs()),
    recv_(Pstream::nProcs()),
    in_(Pstream::nProcs())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::Ostream& Foam::neighbourBuffers::out(const label q)
{
    if (!out_.set(q))
    {
        out_.set(q, new OListStream(IOstream::BINARY));
    }
    return out_[q];
}


void Foam::neighbourBuffers::finishedSends()
{
    List<List<char>> send(out_.size());
    forAll(out_, q)
    {
        if (out_.set(q))
        {
            DynamicList<char> buf;
            out_[q].swap(buf);
            send[q].transfer(buf);
        }
    }
    exchange_.exchange(send, recv_, anyProcessor_);
}


Foam::Istream& Foam::neighbourBuffers::in(const label q)
{
    if (!in_.set(q))
    {
        in_.set(q, new UIListStream(recv_[q], IOstream::BINARY));
    }
    return in_[q];
}


// ************************************************************************* //
