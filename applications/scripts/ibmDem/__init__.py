# SPDX-License-Identifier: GPL-3.0-or-later
"""Python helpers of the project's scripts (applications/scripts, the
tutorials' validate and report scripts) and of the test suite: reading a
case's fields, its particle cloud and the channel statistics.  Plain
python; etc/bashrc puts applications/scripts on PYTHONPATH, and a script
in applications/scripts finds it beside itself."""
