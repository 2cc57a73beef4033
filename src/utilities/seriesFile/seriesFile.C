// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    seriesFile: a restart-safe column file under postProcessing
\*---------------------------------------------------------------------------*/

#include "seriesFile.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "SortableList.H"
#include <sstream>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::seriesFile::seriesFile
(
    const Time& runTime,
    const word& name,
    const word& file,
    const string& header,
    const label precision
)
:
    header_(header),
    precision_(precision)
{
    const fileName dir(runTime.globalPath()/"postProcessing"/name);
    path_ = dir/runTime.timeName()/(file + ".dat");
    if (!Pstream::master())
    {
        return;
    }

    // Every row of the earlier files, by time
    DynamicList<scalarList> rows;
    for (const fileName& t : readDir(dir, fileName::DIRECTORY))
    {
        std::ifstream is((dir/t/(file + ".dat")).c_str());
        std::string line;
        while (std::getline(is, line))
        {
            if (line.empty() || line[0] == '#')
            {
                continue;
            }
            std::istringstream ls(line);
            DynamicList<scalar> row;
            double v;
            while (ls >> v)
            {
                row.append(v);
            }
            if (row.size())
            {
                rows.append(row);
            }
        }
    }
    scalarList times(rows.size());
    forAll(rows, i)
    {
        times[i] = rows[i][0];
    }
    SortableList<scalar> order(times);
    earlier_.setSize(rows.size());
    forAll(order, i)
    {
        earlier_[i] = rows[order.indices()[i]];
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::seriesFile::isNew(const scalar t) const
{
    bool ok =
        earlier_.empty()
     || t > earlier_.last()[0] + 1e-12*max(scalar(1), mag(t));
    Pstream::scatter(ok);
    return ok;
}


void Foam::seriesFile::write(const scalar t, const UList<scalar>& values)
{
    if (!Pstream::master())
    {
        return;
    }
    if (!os_.valid())
    {
        const bool exists = isFile(path_);
        mkDir(path_.path());
        os_.reset(new OFstream(path_, IOstream::ASCII,
            IOstream::currentVersion, IOstream::UNCOMPRESSED, exists));
        if (!exists)
        {
            os_() << "# " << header_.c_str() << nl;
        }
        os_().precision(precision_);
    }
    os_() << t;
    for (const scalar v : values)
    {
        os_() << ' ' << v;
    }
    os_() << endl;
}


// ************************************************************************* //
