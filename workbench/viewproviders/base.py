"""What the workbench's view providers share: one display mode, an icon, and a task
panel that double-click (or Edit) opens; other edit modes (Transform) are FreeCAD's."""

import FreeCADGui

from .. import resources
from ..objects.base import Stateless


class PanelViewProvider(Stateless):
    mode = ""  # the display mode's name
    icon_name = ""  # Resources/icons/<icon_name>.svg

    def panel(self, fp):
        """The task panel that edits fp."""
        raise NotImplementedError

    def getDisplayModes(self, vobj):
        return [self.mode]

    def getDefaultDisplayMode(self):
        return self.mode

    def setDisplayMode(self, mode):
        return mode

    def getIcon(self):
        return resources.icon(self.icon_name)

    def doubleClicked(self, vobj):
        FreeCADGui.ActiveDocument.setEdit(vobj.Object, 0)
        return True

    def setEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        FreeCADGui.Control.showDialog(self.panel(vobj.Object))
        return True

    def unsetEdit(self, vobj, mode=0):
        if mode != 0:
            return None
        FreeCADGui.Control.closeDialog()
        return True
