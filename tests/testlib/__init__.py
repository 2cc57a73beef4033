# SPDX-License-Identifier: GPL-3.0-or-later
"""The test suite's shared code: case builders and run helpers
(testlib.foamcase, testlib.ibmcase, ...).  etc/bashrc puts tests/ on
PYTHONPATH, so tests, validations and benchmarks import it as testlib.*
(and a test imports another folder's module the same way, e.g.
validation.settlingSphere.run)."""
