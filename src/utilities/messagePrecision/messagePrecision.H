// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::messagePrecision

Description
    The precision of the numbers in messages (Info and Pout, the FatalError
    and FatalIOError texts, and the strings a check builds for them), apart
    from that of what is written.  OpenFOAM's Time sets the message streams
    to writePrecision when it reads controlDict, so that at writePrecision
    17 (an exact restart) a message shows 0.1 as 0.10000000000000001.
    set() puts them at digits(): maxDigits (8) significant digits, or
    writePrecision where that is lower.  Fields, restarts and series files
    keep writePrecision: they take IOstream::defaultPrecision(), which set()
    leaves alone.

    An object of the class, while it lives, prints messages at the digits
    it is given (digits() by default) and sets IOstream::defaultPrecision()
    to them, which the streams built in its scope take (the OStringStream
    of a message); its destructor restores both.  Nothing may be written to
    a file in its scope.  A number a check reads back from the log to
    round-off is printed in the scope of one at IOstream::defaultPrecision()
    (the write precision).

Usage
    \verbatim
    #include "createTime.H"
    messagePrecision::set();        // after the Time, and after each
                                    // runTime.run() (a controlDict re-read)
    {
        const messagePrecision messages;    // strings built here print as Info
        OStringStream head;
        head<< "The Courant number " << Co << " is above " << maxCoStop;
        runGuard::stop(bad, head.str(), found.str(), advice);
    }
    {
        // the energies at the write precision: their sum is checked
        const messagePrecision exact(IOstream::defaultPrecision());
        Info<< "DEM energy: kinetic " << K << endl;
    }
    \endverbatim

SourceFiles
    messagePrecision.C

\*---------------------------------------------------------------------------*/

#ifndef messagePrecision_H
#define messagePrecision_H

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class messagePrecision Declaration
\*---------------------------------------------------------------------------*/

class messagePrecision
{
    // Private Data

        //- IOstream::defaultPrecision() before
        const unsigned int defaultPrecision_;

        //- The message streams' precision before
        const int streamPrecision_;


    // Private Member Functions

        //- Set Sout, Serr, Pout, Perr and the FatalError and FatalIOError
        //  texts to p significant digits
        static void setStreams(const int p);


public:

    //- Significant digits of a number in a message, at most: enough to
    //  tell a value from the limit it crossed
    static const int maxDigits = 8;


    // Constructors

        //- Messages, and the streams built while it lives, at p digits
        explicit messagePrecision(const int p = digits());

        //- No copy
        messagePrecision(const messagePrecision&) = delete;
        void operator=(const messagePrecision&) = delete;


    //- Destructor: the precisions as they were
    ~messagePrecision();


    // Static Member Functions

        //- The precision of messages: maxDigits, or
        //  IOstream::defaultPrecision() (writePrecision) where lower
        static int digits();

        //- Set the message streams to digits()
        static void set();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
