"""Where an analysis shows its progress when asked for progress=True: the
reporter a GUI panel offers while it runs the analysis (its bar and its Cancel
button), else FreeCAD's status bar, else a console line per tenth.

A panel cannot hand its bound methods to the call it runs: that call goes
through the Python console, is recorded in macros and replays headless, so it
reads progress=True, and the panel offers its reporter here for the while
(shown_by). Nothing here imports the workbench's GUI modules."""

import contextlib

import FreeCAD

_offered = []  # (progress, cancel) of the panels running an analysis, innermost last


@contextlib.contextmanager
def shown_by(progress, cancel=None):
    """While inside, progress=True reports to progress(done, total, label), and
    cancel() returning True stops the analysis."""
    _offered.append((progress, cancel))
    try:
        yield
    finally:
        _offered.remove((progress, cancel))


def where_the_user_is():
    """(progress, cancel) for progress=True."""
    if _offered:
        return _offered[-1]
    if FreeCAD.GuiUp:
        return status_bar, None
    return console(), None


def status_bar(done, total, label):
    import FreeCADGui  # GUI-only: FreeCAD.GuiUp
    from PySide import QtGui
    FreeCADGui.getMainWindow().statusBar().showMessage(f"Clearance analysis: {done}/{total} {label}")
    QtGui.QApplication.processEvents()


def console():
    """A reporter printing a console line per tenth of the pairs measured."""
    shown = set()

    def report(done, total, label):
        tenth = 10 * done // max(total, 1)
        if tenth not in shown:
            shown.add(tenth)
            FreeCAD.Console.PrintMessage(f"Clearance analysis: {done}/{total} pairs measured\n")
    return report
