"""Python API tests of Clearance (installed as clearance_tests for freecadcmd -t TestClearance)."""
