// SPDX-License-Identifier: GPL-3.0-or-later
// Run controls from controlDict, re-read every step (runTimeModifiable)

const dictionary& controls = runTime.controlDict();

const bool adjustTimeStep = controls.getOrDefault("adjustTimeStep", false);

const scalar maxCo =
    checkedInput::getOrDefault<scalar>(controls, "maxCo", 1, 0, 1.7, true);

const scalar maxDi = checkedInput::getOrDefault<scalar>
(
    controls, "maxDi", crankNicolson ? GREAT : 0.5, 0,
    crankNicolson ? GREAT : 0.6, true
);

const scalar maxDeltaT =
    checkedInput::getOrDefault<scalar>(controls, "maxDeltaT", GREAT, 0, GREAT, true);

// A time step this small means the solution diverges: stop, not crawl on
const scalar minDeltaT = checkedInput::getOrDefault<scalar>
(
    controls, "minDeltaT", 1e-6*startDeltaT, 0, GREAT, true
);

const label progressInterval =
    checkedInput::getOrDefault<label>(controls, "progressInterval", 10, 1, labelMax);
