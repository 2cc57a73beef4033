// Where the wall-clock time of the stages went
{
    const scalar total = max(sum(sectionTime), SMALL);
    const label nSteps = max(progressStep, 1);
    Info<< nl << "Timing of the time steps (wall clock, per step):" << nl;
    forAll(sectionNames, i)
    {
        if (!sectionSolved[i])
        {
            continue;
        }
        Info<< "    " << sectionNames[i].c_str() << ": "
            << sectionTime[i]/nSteps << " s ("
            << label(100*sectionTime[i]/total + 0.5) << "%)" << nl;
    }
    Info<< "    per cell-step: "
        << 1e9*total/nSteps/returnReduce(mesh.nCells(), sumOp<label>())
        << " ns" << nl << endl;
}
