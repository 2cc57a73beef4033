// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demProperties: the keywords of constant/<cloudName>Properties
\*---------------------------------------------------------------------------*/

#include "demProperties.H"
#include "checkedInput.H"
#include "contactModel.H"
#include "demLanes.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::demProperties::readVectorise(const dictionary& dict)
{
    // yes: the widest kernel of this CPU; a named one must be there
    typedef demLanes::isa isa;
    const word w(dict.getOrDefault<word>("vectorise", "yes"));
    const wordList yes({"yes", "on", "true"}), no({"no", "off", "false"});
    isa k = isa::none;
    if (yes.found(w))
    {
        k = demLanes::widest();
    }
    else if (w == "avx2" || w == "avx512")
    {
        k = w == "avx2" ? isa::avx2 : isa::avx512;
        if (!demLanes::cpuHas(k))
        {
            FatalIOErrorInFunction(dict)
                << "Keyword 'vectorise' in dictionary " << dict.name()
                << " is " << w << ", which this CPU does not have; allowed"
                << " here: yes, no"
                << (demLanes::cpuHas(isa::avx2) ? ", avx2" : "")
                << exit(FatalIOError);
        }
    }
    else if (!no.found(w))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'vectorise' in dictionary " << dict.name()
            << " is " << w << "; allowed values are yes (the widest contact"
            << " kernel of the CPU), no (none), avx2, avx512"
            << exit(FatalIOError);
    }
    lanes_ = demLanes::lanes(k);
}


void Foam::demProperties::readPrescribedMotion(const dictionary& dict)
{
    prescribed_ = dict.found("prescribedMotion", keyType::LITERAL);
    if (!prescribed_)
    {
        return;
    }
    if (!dict.isDict("prescribedMotion"))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'prescribedMotion' in dictionary " << dict.name()
            << " must be a dictionary { U (ux uy uz); omega (wx wy wz); }"
            << exit(FatalIOError);
    }
    const dictionary& pm = dict.subDict("prescribedMotion");
    checkedInput::checkKeywords(pm, {"U", "omega"});
    for (const word key : {"U", "omega"})
    {
        if (!pm.found(key, keyType::LITERAL))
        {
            FatalIOErrorInFunction(pm)
                << "Keyword '" << key << "' (a vector) is missing in"
                << " dictionary " << pm.name() << exit(FatalIOError);
        }
    }
    prescribedU_ = pm.get<vector>("U");
    prescribedOmega_ = pm.get<vector>("omega");
}


void Foam::demProperties::readSubSteps(const dictionary& dict)
{
    // auto, or a count
    const std::string allowed("auto or an integer in [1, inf)");
    if (!dict.found("nSubSteps", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'nSubSteps' is missing in dictionary " << dict.name()
            << "; give " << allowed.c_str() << exit(FatalIOError);
    }
    ITstream& is = dict.lookup("nSubSteps");
    const token t(is);
    if (t.isWord() && t.wordToken() == "auto")
    {
        nSubSteps_ = 0;
    }
    else if (t.isLabel() && t.labelToken() >= 1)
    {
        nSubSteps_ = t.labelToken();
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'nSubSteps' in dictionary " << dict.name() << " is "
            << t.info() << "; allowed: " << allowed.c_str()
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demProperties::demProperties(const dictionary& dict)
:
    rhoP_(0),
    rhoF_(0),
    g_(Zero),
    buoyancy_(false),
    holdAll_(false),
    prescribed_(false),
    prescribedU_(Zero),
    prescribedOmega_(Zero),
    lanes_(0),
    nSubSteps_(0),
    substepsPerContact_(10)
{
    checkedInput::checkKeywords
    (
        dict,
        {
            "rhoP", "rhoF", "g", "buoyancy", "nSubSteps",
            "substepsPerContact", "holdAll", "vectorise", "contactModel",
            contactModel::modelType(dict) + "Coeffs",
            "initialParticles", "settle", "prescribedMotion"
        }
    );
    const scalar inf = checkedInput::inf;
    rhoP_ = checkedInput::get<scalar>(dict, "rhoP", 0, inf, true);
    rhoF_ = checkedInput::get<scalar>(dict, "rhoF", 0, inf);
    if (!dict.found("g", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Keyword 'g' (gravity vector [m/s^2], e.g. (0 -9.81 0)) is"
            << " missing in dictionary " << dict.name() << exit(FatalIOError);
    }
    g_ = dict.get<vector>("g");
    buoyancy_ = checkedInput::getSwitch(dict, "buoyancy");
    holdAll_ = checkedInput::getSwitchOrDefault(dict, "holdAll", false);
    readVectorise(dict);
    readPrescribedMotion(dict);
    substepsPerContact_ =
        checkedInput::getOrDefault<scalar>(dict, "substepsPerContact", 10, 1, inf);
    readSubSteps(dict);
}


// ************************************************************************* //
