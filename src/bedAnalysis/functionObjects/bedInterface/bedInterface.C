// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    bedInterface: phi_p, h_b, amplitude, wavelength and celerity
\*---------------------------------------------------------------------------*/

#include "bedInterface.H"
#include "bedProfile.H"
#include "checkedInput.H"
#include "functionObjectKeywords.H"
#include "clockValue.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(bedInterface, 0);
    addToRunTimeSelectionTable(functionObject, bedInterface, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    using namespace Foam;

    scalarField fluctuation(const scalarField& h)
    {
        return h - average(h);
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::functionObjects::bedInterface::openFiles()
{
    const cartesianGrid& grid = cartesianGrid::New(mesh_);
    const label nx = grid.nCells().x();
    const scalar dx = grid.spacing().x();
    std::ostringstream xs, rs;
    for (label i = 0; i < nx; ++i)
    {
        xs << ' ' << grid.origin().x() + (i + 0.5)*dx;
    }
    for (label m = 0; m <= nx/2; ++m)
    {
        rs << ' ' << m*dx;
    }
    const Time& t = time_;
    heightFile_.reset(new seriesFile(t, name(), "bedHeight",
        "time mean min max rms lambda_av"));
    // Full precision: a restart reads its last rows back for the celerity
    profileFile_.reset(new seriesFile(t, name(), "bedProfile",
        "time h_b at x =" + xs.str(), 17));
    correlationFile_.reset(new seriesFile(t, name(), "correlation",
        "time R_h at r_x =" + rs.str()));
    celerityFile_.reset(new seriesFile(t, name(), "celerity",
        "time lag shift celerity"));

    // The last profiles of the run this one continues
    List<scalarList> rows(profileFile_->earlier());
    Pstream::scatter(rows);
    for (label r = max(label(0), rows.size() - celerityLag_); r < rows.size(); ++r)
    {
        if (rows[r].size() == nx + 1)
        {
            times_.append(rows[r][0]);
            fluctuations_.append
            (
                fluctuation(scalarField(SubList<scalar>(rows[r], nx, 1)))
            );
        }
    }
}


void Foam::functionObjects::bedInterface::analyse()
{
    const scalar t = time_.value();

    const clockValue start(true);
    const solidPhase& solid = solidPhase::New(mesh_);
    solid.update(cloudName_, threshold_);
    const scalarField& hb = solid.bedHeight();
    const scalar dx = solid.grid().spacing().x();
    const label nx = hb.size();

    const scalarField hp(fluctuation(hb));
    const scalarField R(bedProfile::correlation(hp, hp));
    const scalar lambda = bedProfile::wavelength(R, dx);
    const scalar rms = std::sqrt(R[0]);

    heightFile_->write(t, scalarList({average(hb), min(hb), max(hb), rms,
        lambda}));
    profileFile_->write(t, hb);
    correlationFile_->write(t, SubList<scalar>(R, nx/2 + 1));

    if (times_.size() >= celerityLag_ && times_.last() < t)
    {
        const label k = times_.size() - celerityLag_;
        const scalarField& h0 = fluctuations_[k];
        const scalar lambda0 =
            bedProfile::wavelength(bedProfile::correlation(h0, h0), dx);
        const scalar s = bedProfile::shift(h0, hp, dx, 0.5*lambda0);
        const scalar lag = t - times_[k];
        celerityFile_->write(t, scalarList({lag, s, s/lag}));
    }
    times_.append(t);
    fluctuations_.append(hp);
    if (times_.size() > celerityLag_)
    {
        for (label k = 1; k < times_.size(); ++k)
        {
            times_[k - 1] = times_[k];
            fluctuations_[k - 1].transfer(fluctuations_[k]);
        }
        times_.setSize(celerityLag_);
        fluctuations_.setSize(celerityLag_);
    }

    if (writeFields_)
    {
        solid.write();
    }
    Info<< type() << ' ' << name() << ": " << solid.state().size()
        << " particles, <h_b>_x " << average(hb) << " rms " << rms
        << " lambda_av " << lambda << " (" << double(start.elapsed())
        << " s)" << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::bedInterface::bedInterface
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    bedFunctionObject(name, runTime, dict),
    threshold_(0.1),
    celerityLag_(1),
    writeFields_(true)
{
    read(dict);
    openFiles();
    start();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::bedInterface::read(const dictionary& dict)
{
    bedFunctionObject::read(dict);
    checkedInput::checkKeywords
    (
        dict,
        functionObjectKeywords
        ({"cloud", "threshold", "celerityLag", "writeFields"})
    );
    cloudName_ = dict.getOrDefault<word>("cloud", "particles");
    threshold_ = checkedInput::getOrDefault<scalar>
    (
        dict, "threshold", 0.1, 0, 1, true, true
    );
    celerityLag_ = checkedInput::getOrDefault<label>
    (
        dict, "celerityLag", 1, 1, labelMax
    );
    writeFields_ = checkedInput::getSwitchOrDefault(dict, "writeFields", true);
    return true;
}



// ************************************************************************* //
