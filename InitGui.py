# Clearance workbench: registration only. Commands are imported when the
# workbench is first activated, so FreeCAD starts as fast as without it.
# FreeCAD runs this file with exec(): names imported at its top level are not
# visible inside the methods, so each method imports what it uses.
import FreeCADGui


class ClearanceWorkbench(FreeCADGui.Workbench):
    MenuText = "Clearance"
    ToolTip = "Certified minimum distance and clearance between faces and solids"

    def __init__(self):
        import importlib.util
        import os
        spec = importlib.util.find_spec("clearance")
        addon = os.path.dirname(list(spec.submodule_search_locations)[0]) if spec else ""
        self.__class__.Icon = os.path.join(addon, "Resources", "icons", "Clearance.svg")

    def Initialize(self):
        from clearance import commands
        from clearance.observers import live
        self.appendToolbar("Clearance", commands.TOOLBAR)
        self.appendMenu("Clearance", commands.MENU)
        live.start()  # Clearance objects follow moving parts from now on

    def GetClassName(self):
        return "Gui::PythonWorkbench"


class ClearancePreferences:
    """Preferences > Clearance; the page itself loads when the dialog opens."""

    def __init__(self, parent=None):
        from clearance.gui.preferences_page import PreferencesPage
        self.page = PreferencesPage(parent)
        self.form = self.page.form

    def loadSettings(self):
        self.page.loadSettings()

    def saveSettings(self):
        self.page.saveSettings()


FreeCADGui.addWorkbench(ClearanceWorkbench())
FreeCADGui.addPreferencePage(ClearancePreferences, "Clearance")
