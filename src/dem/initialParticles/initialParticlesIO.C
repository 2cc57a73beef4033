// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    initialParticles: the text file of particles
\*---------------------------------------------------------------------------*/

#include "initialParticles.H"
#include "checkedInput.H"
#include <fstream>
#include <sstream>
#include <vector>
#include <cstdlib>

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::initialParticles::readFile
(
    const dictionary& coeffs,
    const fileName& caseDir
)
{
    checkedInput::checkKeywords(coeffs, {"file"});
    fileName name(coeffs.get<fileName>("file"));
    name.expand();
    if (!name.isAbsolute())
    {
        name = caseDir/name;
    }

    std::ifstream is(name.c_str());
    if (!is.good())
    {
        FatalIOErrorInFunction(coeffs)
            << "Cannot open the file " << name << " of keyword 'file' in "
            << coeffs.name() << exit(FatalIOError);
    }

    DynamicList<point> x;
    DynamicList<scalar> d;
    DynamicList<bool> fixed;
    std::string line;
    for (label lineNo = 1; std::getline(is, line); ++lineNo)
    {
        line = line.substr(0, line.find('#'));
        std::istringstream ls(line);
        std::vector<std::string> words;
        for (std::string w; ls >> w; )
        {
            words.push_back(w);
        }
        if (words.empty())
        {
            continue;
        }
        scalar v[5] = {0, 0, 0, 0, 0};
        bool ok = words.size() == 4 || words.size() == 5;
        for (size_t k = 0; ok && k < words.size(); ++k)
        {
            char* end = nullptr;
            v[k] = std::strtod(words[k].c_str(), &end);
            ok = *end == '\0';
        }
        ok = ok && (v[4] == 0 || v[4] == 1);
        if (!ok)
        {
            FatalErrorInFunction
                << "File " << name << ", line " << lineNo
                << ": expected 'x y z d [fixed]' with fixed 0 or 1, got '"
                << line.c_str() << "'" << exit(FatalError);
        }
        const point p(v[0], v[1], v[2]);
        const scalar di = v[3];
        if (!(di > 0))
        {
            FatalErrorInFunction
                << "File " << name << ", line " << lineNo << ": diameter "
                << di << "; allowed range is (0, inf)" << exit(FatalError);
        }
        x.append(p);
        d.append(di);
        fixed.append(v[4] == 1);
    }
    if (x.empty())
    {
        FatalErrorInFunction
            << "File " << name << " holds no particles" << exit(FatalError);
    }
    x_ = x;
    d_ = d;
    fixed_ = fixed;
}


// ************************************************************************* //
