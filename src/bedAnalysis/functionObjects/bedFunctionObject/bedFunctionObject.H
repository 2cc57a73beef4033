// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::bedFunctionObject

Description
    What the bed-analysis function objects (bedInterface, particleFlux,
    bedFlowParameters) share: they analyse the particle state written at a
    time (<time>/lagrangian/<cloud>/), once per time: execute() analyses
    the current time unless the object's series already holds it (a
    restart), and in a run the start time is analysed too when its state
    is there and not yet recorded (start(), called by each constructor),
    so that a restarted run continues its series without gaps or
    duplicates.

Usage
    A derived class gives the analysis and the series that records it:
    \verbatim
    class myAnalysis : public bedFunctionObject
    {
        autoPtr<seriesFile> file_;
        virtual const seriesFile& record() const { return file_(); }
        virtual void analyse();
    };
    \endverbatim
    and its constructor ends with start().  Keywords: see each class.

SourceFiles
    bedFunctionObject.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_bedFunctionObject_H
#define functionObjects_bedFunctionObject_H

#include "fvMeshFunctionObject.H"
#include "seriesFile.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

class bedFunctionObject
:
    public fvMeshFunctionObject
{
protected:

    // Protected data

        //- The demCloud analysed
        word cloudName_;


    // Protected Member Functions

        //- The series whose times tell what is recorded
        virtual const seriesFile& record() const = 0;

        //- Analyse the current time and write the rows
        virtual void analyse() = 0;

        //- In a run: analyse the start time if its state is there
        void start();


public:

    // Constructors

        bedFunctionObject
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~bedFunctionObject() = default;


    // Member Functions

        //- Analyse the current time unless recorded
        virtual bool execute();

        //- Nothing more: execute writes the rows
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
