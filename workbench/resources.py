"""Paths of the addon's resources (icons, .ui files), wherever it is installed."""

import os

ADDON_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def icon(name):
    """Path of Resources/icons/<name>.svg."""
    return os.path.join(ADDON_DIR, "Resources", "icons", name + ".svg")


def ui(name):
    """Path of Resources/ui/<name>.ui."""
    return os.path.join(ADDON_DIR, "Resources", "ui", name + ".ui")
