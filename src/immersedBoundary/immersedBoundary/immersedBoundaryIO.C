// SPDX-License-Identifier: GPL-3.0-or-later
#include "immersedBoundary.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::immersedBoundary::report(Ostream& os) const
{
    if (!active_)
    {
        return;
    }
    os  << "Immersed boundaries: " << nMarkersOwned_ << " markers,"
        << " residual |U_d - U| max " << residualMax_
        << " rms " << residualRms_ << endl;
}


void Foam::immersedBoundary::writeTiming(Ostream& os) const
{
    if (!active_ || markerPasses_ == 0)
    {
        return;
    }
    const char* parts[3] =
    {
        "markers and exchange of spheres", "interpolation and exchange",
        "spreading"
    };
    os  << "Immersed boundaries, wall time per marker-pass (this processor, "
        << markerPasses_ << " marker-passes):" << nl;
    for (label i = 0; i < 3; ++i)
    {
        os  << "    " << parts[i] << ": "
            << 1e9*wallTime_[i]/markerPasses_ << " ns" << nl;
    }
    os  << "    of which waiting for other processors' partial sums: "
        << 1e9*bodies_.waitTime()/markerPasses_ << " ns" << nl
        << "    total: "
        << 1e9*(wallTime_[0] + wallTime_[1] + wallTime_[2])/markerPasses_
        << " ns" << endl;
}


// ************************************************************************* //
