// SPDX-License-Identifier: GPL-3.0-or-later
#include "couplingMode.H"
#include "immersedBoundary.H"
#include "IOdictionary.H"
#include "checkedInput.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::couplingMode::mode> Foam::couplingMode::modeNames
({
    {mode::fluid, "fluid"},
    {mode::dem, "dem"},
    {mode::fixedBed, "fixedBed"},
    {mode::coupled, "coupled"}
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::couplingMode::couplingMode
(
    const fvMesh& mesh,
    const immersedBoundary& ibm
)
:
    mode_(ibm.active() ? mode::coupled : mode::fluid)
{
    IOdictionary dict
    (
        IOobject
        (
            "couplingProperties",
            mesh.time().constant(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        )
    );
    if (!checkedInput::present(dict))
    {
        Info<< "Mode " << name() << " (no constant/couplingProperties:"
            << " immersed boundaries " << (ibm.active() ? "active" : "off")
            << ")" << nl << endl;
        return;
    }
    checkedInput::checkKeywords(dict, {"mode"});
    mode_ = checkedInput::getEnum(dict, "mode", modeNames);
    if (immersed() && !ibm.active())
    {
        FatalIOErrorInFunction(dict)
            << "Mode " << name() << " (keyword 'mode' in " << dict.name()
            << ") puts the particles into the flow: it needs"
            << " constant/immersedBoundaryProperties with 'active yes'"
            << " (modes fluid and dem need neither)" << exit(FatalIOError);
    }
    Info<< "Mode " << name() << " (" << dict.name() << ")"
        << (!immersed() && ibm.active() ? ": immersed boundaries not used" : "")
        << nl << endl;
}


// ************************************************************************* //
