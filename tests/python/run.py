"""Runs tests/python/test_*.py and ends with 'python: N passed, M failed'.

Under freecadcmd (`freecadcmd tests/python/run.py`) or /usr/bin/python3, where
/usr/lib/freecad/lib and FreeCAD's Mod folder are put on sys.path first. The exit code is set with
os._exit, since freecadcmd would otherwise return 0 whatever happened."""

import os
import sys
import unittest

sys.path.append("/usr/lib/freecad/lib")
sys.path.append("/usr/share/freecad/Mod")  # as freecadcmd has it: each workbench's objects restore (PartDesign)
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

label = os.environ.get("CLEARANCE_SUITE_LABEL", "python")
suite = unittest.defaultTestLoader.discover(HERE, pattern="test_*.py", top_level_dir=HERE)
result = unittest.TextTestRunner(stream=sys.stdout, verbosity=2).run(suite)
failed = len(result.failures) + len(result.errors)
passed = result.testsRun - failed - len(result.skipped)
print(f"{label}: {passed} passed, {failed} failed, {len(result.skipped)} skipped", flush=True)
sys.stdout.flush()
os._exit(0 if failed == 0 and result.testsRun > 0 else 1)
