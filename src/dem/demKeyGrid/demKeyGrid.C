// SPDX-License-Identifier: GPL-3.0-or-later
/*---------------------------------------------------------------------------*\
    demKeyGrid: the key grid of a demCloud and the spatial sort
\*---------------------------------------------------------------------------*/

#include "demKeyGrid.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demKeyGrid::demKeyGrid(const point& lo, const point& hi)
:
    lo_(lo),
    hi_(hi),
    keyCells_(Zero),
    keyCellSize_(Zero),
    keyLo_(Zero),
    keyHi_(Zero)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demKeyGrid::setup
(
    const scalar cutoff,
    const point& boxLo,
    const point& boxHi
)
{
    for (direction d = 0; d < 3; ++d)
    {
        const scalar L = hi_[d] - lo_[d];
        keyCells_[d] = max(label(1), label(L/cutoff));
        keyCellSize_[d] = L/keyCells_[d];
    }
    keyLo_ = keyCell(boxLo);
    keyHi_ = keyCell(boxHi);
}


void Foam::demKeyGrid::sort
(
    demParticles& particles,
    const labelUList& kept
)
{
    // Keys from the cells of the global key grid (the same in serial and
    // in parallel: every sum then has the same order), and the owned
    // particles in key order: by cell (lexicographic, so that a particle's
    // partners come in a few streams through memory, which the hardware
    // prefetches; a Z-order was slower), then by id.  All owned centres
    // lie in this processor's box now, so their cells in [keyLo_, keyHi_].
    // Only the particles kept: the others have left.
    const labelVector n(keyHi_ - keyLo_ + labelVector::one);
    const label nCells = n.x()*n.y()*n.z();
    labelList& start = keyCellStart_;
    start.setSize(nCells + 1);
    start = 0;
    List<sortKey>& key = particles.key();
    key.setSize(particles.size());
    DynamicList<label>& cell = cell_;
    cell.setSize(particles.size());
    for (const label i : kept)
    {
        const labelVector c(keyCell(particles.x()[i]));
        const labelVector l(c - keyLo_);
        cell[i] = l.x() + n.x()*(l.y() + n.y()*l.z());
        const sortKey global =
            c.x()
          + sortKey(keyCells_.x())*(c.y() + sortKey(keyCells_.y())*c.z());
        key[i] = (global << 32) | (sortKey(27)*sortKey(particles.id()[i]) + 13);
        ++start[cell[i] + 1];
    }
    for (label c = 0; c < nCells; ++c)
    {
        start[c + 1] += start[c];
    }

    // Counting sort by cell, then insertion by key within each cell (a
    // cell holds a few particles)
    labelList& order = order_;
    order.setSize(kept.size());
    for (const label i : kept)
    {
        order[start[cell[i]]++] = i;
    }
    for (label c = nCells; c > 0; --c)
    {
        start[c] = start[c - 1];
    }
    start[0] = 0;
    for (label c = 0; c < nCells; ++c)
    {
        for (label k = start[c] + 1; k < start[c + 1]; ++k)
        {
            const label i = order[k];
            label m = k;
            while (m > start[c] && key[order[m - 1]] > key[i])
            {
                order[m] = order[m - 1];
                --m;
            }
            order[m] = i;
        }
    }

    bool same = order.size() == particles.size();
    forAll(order, k)
    {
        same = same && order[k] == k;
    }
    if (!same)
    {
        particles.subset(order);
    }
}


// ************************************************************************* //
