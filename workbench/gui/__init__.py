"""GUI-only parts of the workbench: view provider, live updates, task panel,
preferences page. Imported only when FreeCAD.GuiUp."""
