"""The workbench's task panels: editing a Clearance object, the clearance analysis (GUI only)."""
