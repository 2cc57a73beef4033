// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::neighbourBuffers

Description
    Binary streams to and from the neighbours of a neighbourExchange, used
    as PstreamBuffers are: write to out(q), finishedSends(), then read
    from in(q) where received(q).  The data travel to the neighbours alone
    (neighbourExchange::exchange), bit for bit.

Usage
    \verbatim
    neighbourBuffers buffers(cloud.exchange());
    for (const label q : cloud.exchange().neighbours())
    {
        buffers.out(q) << scalarList(...);
    }
    buffers.finishedSends();
    for (const label q : cloud.exchange().neighbours())
    {
        if (buffers.received(q))
        {
            const scalarList data(buffers.in(q));
        }
    }
    \endverbatim

SourceFiles
    neighbourBuffers.C

\*---------------------------------------------------------------------------*/

#ifndef neighbourBuffers_H
#define neighbourBuffers_H

#include "neighbourExchange.H"
#include "OListStream.H"
#include "UIListStream.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class neighbourBuffers
{
    // Private data

        const neighbourExchange& exchange_;

        //- Any processor may be written to (a collective fallback)
        const bool anyProcessor_;

        PtrList<OListStream> out_;
        List<List<char>> recv_;
        PtrList<UIListStream> in_;


public:

    // Constructors

        //- Buffers for the neighbours of exchange, or for any processor
        explicit neighbourBuffers
        (
            const neighbourExchange& exchange,
            const bool anyProcessor = false
        );

        //- No copy construct
        neighbourBuffers(const neighbourBuffers&) = delete;


    // Member Functions

        //- The stream to processor q
        Ostream& out(const label q);

        //- Send what was written and receive (collective)
        void finishedSends();

        //- Whether q sent anything
        bool received(const label q) const
        {
            return recv_[q].size() > 0;
        }

        //- The stream from q
        Istream& in(const label q);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
