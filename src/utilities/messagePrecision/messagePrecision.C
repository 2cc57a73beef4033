// SPDX-License-Identifier: GPL-3.0-or-later

#include "messagePrecision.H"
#include "IOstreams.H"
#include "error.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::messagePrecision::setStreams(const int p)
{
    // The streams Time::readDict sets from writePrecision
    Sout.precision(p);
    Serr.precision(p);
    Pout.precision(p);
    Perr.precision(p);
    FatalError().precision(p);
    FatalIOError.error::operator()().precision(p);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::messagePrecision::messagePrecision(const int p)
:
    defaultPrecision_(IOstream::defaultPrecision()),
    streamPrecision_(Sout.precision())
{
    IOstream::defaultPrecision(p);
    setStreams(p);
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::messagePrecision::~messagePrecision()
{
    IOstream::defaultPrecision(defaultPrecision_);
    setStreams(streamPrecision_);
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

int Foam::messagePrecision::digits()
{
    const int write = IOstream::defaultPrecision();
    return write < maxDigits ? write : maxDigits;
}


void Foam::messagePrecision::set()
{
    setStreams(digits());
}


// ************************************************************************* //
