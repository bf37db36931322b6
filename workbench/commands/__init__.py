"""GUI commands of the Clearance workbench; imported only when the GUI is up."""

from . import about, analyze, measure, overlap, sweep  # noqa: F401  (each registers its commands)

TOOLBAR = ["Clearance_PointFace", "Clearance_FaceClearance", "Clearance_SolidClearance", "Separator",
           "Clearance_Analysis", "Clearance_ShowOverlap", "Clearance_Sweep"]
MENU = TOOLBAR + ["Separator", "Clearance_About"]
