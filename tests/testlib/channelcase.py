# SPDX-License-Identifier: GPL-3.0-or-later
"""Small turbulent-channel cases for the flowStatistics tests.

Re_b = U_b 2h/nu = 5600 (closed, h = 1) or U_b h/nu = 2800 (open, depth 1),
box 2 pi h x Ly x pi h, the cartesian operators with explicit viscous terms,
started from setTurbulentChannelFlow, with the convection of
tutorials/ibmDemFoam/channel180 (linear).
"""
import argparse
import math
import os

from testlib import foamcase as fc

NU = 2.0 / 5600
# u_tau of MKM's Re_tau = 178.12 at h = 1
UTAU_MKM = 178.12 * NU


def statistics_dict(averagingStart, extra=""):
    return """functions
{
    channelStatistics
    {
        type flowStatistics;
        libs ("libflowStatistics.so");
        writeControl writeTime;
        averagingStart %r;
        %s
    }
}
""" % (averagingStart, extra)


def make(name, n, top="wall", endTime=1.0, writeInterval=None, averagingStart=0.0,
         nu=NU, maxCo=1.0, decomposition=None, functions=None, writeFormat="ascii", L=None,
         trigger=()):
    """Mesh a channel, set the initial field (setTurbulentChannelFlow with
    the options `trigger`); return the case folder."""
    L = L or (2 * math.pi, 2.0 if top == "wall" else 1.0, math.pi)
    control = ("libs (\"libfftPoisson.so\" \"libflowStatistics.so\");\n"
               "writeFormat %s;\nadjustTimeStep yes; maxCo %r; maxDi 0.5; maxDeltaT 1;\n"
               "progressInterval 100;\n" % (writeFormat, maxCo)
               + (functions if functions is not None else statistics_dict(averagingStart)))
    case = fc.channel_case(name, n, L, top=top, nu=nu, endTime=endTime, deltaT=0.01,
                           viscous="explicit", control=control, writeInterval=writeInterval,
                           p_tol=1e-10, p_solver="FFT", u_solver="FFT", operators="cartesian",
                           decomposition=decomposition, convection="linear")
    fc.run(case, ["setTurbulentChannelFlow"] + list(trigger), "setTurbulentChannelFlow")
    return case


def start(name, wrong):
    """Command line (--wrong, one of the choices in wrong) and the test's Check."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--wrong", choices=wrong)
    return parser.parse_args(), fc.Check(name)


def edit(case, rel, change):
    """Rewrite case/rel as change(text)."""
    path = os.path.join(case, rel)
    with open(path) as f:
        text = f.read()
    with open(path, "w") as f:
        f.write(change(text))
