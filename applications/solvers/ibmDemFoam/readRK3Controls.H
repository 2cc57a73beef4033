// SPDX-License-Identifier: GPL-3.0-or-later
// Run controls from controlDict, re-read every step (runTimeModifiable)

const dictionary& controls = runTime.controlDict();

const bool adjustTimeStep = controls.getOrDefault("adjustTimeStep", false);

// Up to the convection's stability limit (fourthOrder 1.26), 1.7 at most
if
(
    controls.found("maxCo", keyType::LITERAL)
 && controls.get<scalar>("maxCo", keyType::LITERAL) > courantLimit
)
{
    FatalIOErrorInFunction(controls)
        << "Keyword 'maxCo' in dictionary " << controls.name() << " is "
        << controls.get<scalar>("maxCo", keyType::LITERAL)
        << ", above " << courantLimit << ", the RK3 stability limit of the"
        << " convection of system/fvSolution RK3 (fourthOrder 1.26, cubic"
        << " 1.36, linear 1.7): lower maxCo or choose another convection"
        << exit(FatalIOError);
}
const scalar maxCo = checkedInput::getOrDefault<scalar>
(
    controls, "maxCo", min(1.0, courantLimit), 0, min(1.7, courantLimit), true
);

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
