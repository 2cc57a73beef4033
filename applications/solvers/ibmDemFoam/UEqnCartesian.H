// Stage momentum step of UEqn.H on the (i,j,k) structure (RK3 operators
// cartesian): the same equations, the Helmholtz solve done directly

if (stage == 0)
{
    #include "timeOutsideStages.H"
}

const scalar dt = runTime.deltaTValue();
const scalar dtk = 2*lowStorageRK3::alpha[stage]*dt;

cartesianOps->explicitTerms
(
    U, phi, driving->value(), nu.value(), stage, dt, crankNicolson
);
section(0);

if (forcing)
{
    cartesianOps->predictor
    (
        p, nu.value(), stage, dt, crankNicolson, uTilde
    );
}
#include "forcing.H"
section(5);

cartesianOps->solveMomentum
(
    U, p, fIbm, forcing, nu.value(), stage, dt, crankNicolson
);

driving->correct(U, dtk);
section(1);
