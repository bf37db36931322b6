# FreeCAD's test runner entry: `freecadcmd -t TestClearance` runs the Python
# API tests of the installed addon (Init.py registers this module).
from clearance_tests.test_api import *  # noqa: F401,F403
