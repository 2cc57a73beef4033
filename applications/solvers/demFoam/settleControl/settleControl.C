// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    settleControl: kinetic-energy stop of a bed settle
\*---------------------------------------------------------------------------*/

#include "settleControl.H"
#include "checkedInput.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::settleControl::writeProperties() const
{
    const fvMesh& mesh = mesh_;
    IOdictionary state
    (
        IOobject
        (
            "settleProperties",
            mesh.time().timeName(),
            "uniform",
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    state.add("armed", armed_);
    state.regIOobject::write();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::settleControl::settleControl(const demCloud& dem, const fvMesh& mesh)
:
    mesh_(mesh),
    active_(dem.dict().isDict("settle")),
    ratio_(0),
    writeBed_(true),
    bedTime_(0),
    armed_(false),
    settled_(false)
{
    if (active_)
    {
        const dictionary& dict = dem.dict().subDict("settle");
        checkedInput::checkKeywords
        (
            dict, {"kineticEnergyRatio", "writeBed", "bedTime"}
        );
        ratio_ = checkedInput::get<scalar>
        (
            dict, "kineticEnergyRatio", 0, checkedInput::inf, true
        );
        writeBed_ = checkedInput::getSwitchOrDefault(dict, "writeBed", true);
        bedTime_ = dict.getOrDefault<scalar>("bedTime", 0);
    }

    IOdictionary state
    (
        IOobject
        (
            "settleProperties",
            mesh.time().timeName(),
            "uniform",
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        )
    );
    armed_ = state.getOrDefault<bool>("armed", false);

    if (active_)
    {
        Info<< "settle: until kinetic/(weight D) < " << ratio_
            << (armed_ ? " (threshold passed before)" : "") << nl << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::settleControl::settled(const demCloud& dem)
{
    if (!active_)
    {
        return false;
    }
    const scalar WD = dem.diagnostics().weightTimesDiameter();
    const scalar r = WD > 0 ? dem.diagnostics().kineticEnergy()/WD : 0;
    armed_ = armed_ || r > ratio_;
    settled_ = armed_ && r < ratio_;
    return settled_;
}


void Foam::settleControl::write(demCloud& dem, Time& runTime) const
{
    if (runTime.writeTime())
    {
        writeProperties();
    }
    if (settled_)
    {
        Info<< "settle: settled at time " << runTime.timeName() << endl;
        if (writeBed_)
        {
            dem.stop();
            const scalar t = runTime.value();
            const label index = runTime.timeIndex();
            runTime.setTime(bedTime_, 0);
            dem.writeState();
            writeProperties();
            Info<< "settle: bed of " << dem.diagnostics().nParticles()
                << " particles, at rest, written to time " << runTime.timeName() << endl;
            runTime.setTime(t, index);
        }
    }
}


// ************************************************************************* //
