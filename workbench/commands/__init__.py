"""GUI commands of the Clearance workbench; imported only when the GUI is up."""

from . import about  # noqa: F401  (registers Clearance_About)

TOOLBAR = ["Clearance_About"]
MENU = ["Clearance_About"]
