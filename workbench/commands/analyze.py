"""Clearance analysis: opens the task panel for the selected objects among
themselves (or against the rest of the document); no selection: every part."""

import FreeCAD
from FreeCAD import Qt
import FreeCADGui

from .. import resources
from ..taskpanels.analysis import AnalysisPanel

QT_TRANSLATE_NOOP = Qt.QT_TRANSLATE_NOOP  # marks strings for translation; FreeCAD translates at display


class Analysis:
    def GetResources(self):
        return {"Pixmap": resources.icon("Clearance_Analysis"),
                "MenuText": QT_TRANSLATE_NOOP("Clearance_Analysis", "Clearance analysis..."),
                "ToolTip": QT_TRANSLATE_NOOP("Clearance_Analysis",
                                             "Certified clearance of every pair of parts: the selection among "
                                             "itself or against the rest, with a minimum clearance and exclusions")}

    def IsActive(self):
        return FreeCAD.ActiveDocument is not None and FreeCADGui.Control.activeDialog() is False

    def Activated(self):
        panel = AnalysisPanel(FreeCAD.ActiveDocument, FreeCADGui.Selection.getSelection())
        FreeCADGui.Control.showDialog(panel)
        return panel


FreeCADGui.addCommand("Clearance_Analysis", Analysis())
