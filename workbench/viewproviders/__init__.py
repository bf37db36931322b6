"""How the workbench's objects look in the 3D view (GUI only)."""
