"""GUI-only helpers that are neither a command, a task panel nor a view provider:
the Python console idiom of the commands and panels, the preferences page.
Imported only when FreeCAD.GuiUp."""
