# Clearance: non-GUI initialisation. The Python API is `import clearance`;
# its unit tests run with `freecadcmd -t TestClearance`.
import FreeCAD

FreeCAD.__unit_test__ += ["TestClearance"]
