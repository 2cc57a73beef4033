# SPDX-License-Identifier: GPL-3.0-or-later
"""The verdict of a validation run: its headline figures against bounds.

Each tests/validation/<case>/run.py states a bound for each figure it
guards (set from the figure of its full run and a margin, given in its
README) and ends with Bounds.done(): exit 0 when every figure lies within
its bound, 1 otherwise.  A figure that is missing (None) or not finite is
outside every bound.  guarded(main) runs a validation's main and turns a
run that stopped (fc.RunError: a FatalError, a signal) into a clear message
and exit code 1, without a Python traceback hiding it.

A quick mode (--quick) runs a coarse, short version in tests/work only:
quick_name(name) gives its case names (they never share a folder with the
full run), and it writes nothing under tests/results.

    from testlib import validation as vd
    b = vd.Bounds("stokes array")
    b.within("K / K_Zick&Homsy - 1 at phi 0.216, D/dx 8", err, 0.10, 0.16)
    b.done()
"""
import math
import sys

from testlib import foamcase as fc

QUICK_PREFIX = "quick-"


def quick_name(name, quick=True):
    """The case name of a quick run (prefixed), or name itself."""
    return QUICK_PREFIX + name if quick else name


def finite(value):
    try:
        return value is not None and math.isfinite(value)
    except TypeError:
        return False


class Bounds:
    """Collects figures checked against [low, high]; done() exits 1 if any
    lies outside (or is missing or not finite)."""

    def __init__(self, name):
        self.name = name
        self.failed = []
        self.rows = []

    def within(self, what, value, low, high, fmt="%.4g"):
        ok = finite(value) and low <= value <= high
        shown = fmt % value if finite(value) else repr(value)
        line = "%s %s = %s, bound [%s, %s]" % ("ok  " if ok else "FAIL", what, shown,
                                              fmt % low, fmt % high)
        print("  " + line, flush=True)
        self.rows.append({"figure": what, "value": value if finite(value) else None,
                          "bound": [low, high], "within": ok})
        if not ok:
            self.failed.append(what)
        return ok

    def that(self, ok, what):
        """A condition that is not a number (the run finished, a particle kept)."""
        print("  %s %s" % ("ok  " if ok else "FAIL", what), flush=True)
        self.rows.append({"figure": what, "within": bool(ok)})
        if not ok:
            self.failed.append(what)
        return ok

    def done(self):
        if self.failed:
            print("%s: %d figure(s) outside their bounds: %s"
                  % (self.name, len(self.failed), "; ".join(self.failed)), flush=True)
            sys.exit(1)
        print("%s: every figure within its bound" % self.name, flush=True)
        sys.exit(0)


def guarded(main):
    """Run main(); a run that stopped (RunError) is a failure with its
    message, exit code 1."""
    try:
        main()
    except fc.RunError as e:
        print("FAIL the run stopped before its end: %s" % e, flush=True)
        sys.exit(1)
