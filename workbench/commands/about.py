"""About: the library version and the compute devices this process found."""

import FreeCAD
from FreeCAD import Qt
import FreeCADGui
from PySide import QtGui

from .. import devices, resources, version

QT_TRANSLATE_NOOP = Qt.QT_TRANSLATE_NOOP  # marks strings for translation; FreeCAD translates at display


def about_text():
    """The About text, also printed to the report view."""
    found, notice = devices()
    lines = [f"Clearance {version()}",
             "Certified minimum distance and clearance between trimmed NURBS faces and solids.",
             "",
             "Compute devices:"]
    for d in found:
        extra = f" ({d['version']})" if d["version"] else ""
        lines.append(f"  {d['platform']}: {d['name']} [{d['type']}]{extra}")
    if notice:
        lines.append(f"  note: {notice}")
    return "\n".join(lines)


class AboutCommand:
    def GetResources(self):
        return {"Pixmap": resources.icon("Clearance_About"),
                "MenuText": QT_TRANSLATE_NOOP("Clearance_About", "About Clearance"),
                "ToolTip": QT_TRANSLATE_NOOP("Clearance_About",
                                             "Library version and the compute devices found")}

    def IsActive(self):
        return True

    def Activated(self):
        try:
            text = about_text()
        except Exception as exc:  # never take FreeCAD down with us
            text = f"Clearance could not load its library: {exc}"
            FreeCAD.Console.PrintError(text + "\n")
        FreeCAD.Console.PrintMessage(text + "\n")
        QtGui.QMessageBox.information(FreeCADGui.getMainWindow(), "About Clearance", text)


FreeCADGui.addCommand("Clearance_About", AboutCommand())
