// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::seriesFile

Description
    A time series written as a column file with a header line,
    postProcessing/<name>/<startTime>/<file>.dat (master only), that a
    restarted run continues without gaps or duplicates: at construction
    the files of the same name under every postProcessing/<name>/<time>/
    are read, and a row is written only for a time later than all the
    times they hold (a file of the same start time is appended to).
    The earlier rows are available, e.g. for quantities over a lag.
    Rows have 15 significant digits; 17 for a series a restart reads back
    as state (it then continues to the last bit).

Usage
    \verbatim
    seriesFile out(mesh.time(), name(), "bedHeight", "time mean min max");
    if (out.isNew(t)) { out.write(t, values); }
    \endverbatim

SourceFiles
    seriesFile.C

\*---------------------------------------------------------------------------*/

#ifndef seriesFile_H
#define seriesFile_H

#include "Time.H"
#include "scalarList.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class seriesFile
{
    // Private data

        fileName path_;
        string header_;

        //- Significant digits of the values
        const label precision_;

        //- Rows of the existing files (time first), in time order
        List<scalarList> earlier_;

        autoPtr<OFstream> os_;


public:

    // Constructors

        seriesFile
        (
            const Time& runTime,
            const word& name,
            const word& file,
            const string& header,
            const label precision = 15
        );


    // Member Functions

        //- Rows written before this run, ordered by time
        const List<scalarList>& earlier() const { return earlier_; }

        //- Is t later than every recorded time?
        bool isNew(scalar t) const;

        //- Write a row: t and the values (master only)
        void write(scalar t, const UList<scalar>& values);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
