"""What differs between the FreeCAD versions we run on (0.20 on Debian 12, 1.0 on
Debian 13), in one place. Everything else is the same API on both.

- 1.0 renamed an attached object's `Support` to `AttachmentSupport`.
- 1.0 has the Assembly workbench (assembly.py knows it; 0.20 has no assemblies or joints).
- 1.0's `Part.makeCompound` crashes the process outside FreeCAD's own interpreter
  (/usr/bin/python3; a segmentation fault in Part::Module::makeCompound), where
  `Part.Compound(shapes)` makes the same compound on both: we use that, tests included.
- 1.0 under /usr/bin/python3 restores joints without their proxy unless JointObject
  is imported first (preload_scripted_modules).
- 1.0 gives an origin's axes and planes a shape (0.20 a null one): what sizes a view
  leaves shapes far larger than the parts out (the GUI suite's view fitting).
"""

# The property through which an attached object (a sketch on a face, a datum) names
# what it is attached to: 0.20's name, then 1.0's.
ATTACHMENT_SUPPORT = ("Support", "AttachmentSupport")


def attachment_support(obj):
    """The name of obj's attachment property on this FreeCAD."""
    for name in reversed(ATTACHMENT_SUPPORT):
        if hasattr(obj, name):
            return name
    raise AttributeError(f"{obj.Label} is not attachable")


def attach(obj, support, map_mode):
    """Attach obj (a sketch, a datum) to support [(object, element)] with map_mode."""
    setattr(obj, attachment_support(obj), support)
    obj.MapMode = map_mode


# What /usr/bin/python3 needs on sys.path to be FreeCAD as freecadcmd is: its library; its
# Mod folder, where a restoring document finds each object type's module (PartDesign
# bodies, sketches); FreeCAD 1.0's Assembly folder, whose JointObject module restores
# joints, and Ext, whose PySide names the Qt that JointObject imports.
FREECAD_FOLDERS = ("/usr/lib/freecad/lib", "/usr/share/freecad/Mod", "/usr/share/freecad/Mod/Assembly",
                   "/usr/share/freecad/Ext")


def freecad_on_path():
    """FreeCAD's modules for /usr/bin/python3 as freecadcmd has them (the folders that
    exist here); returns the FreeCAD module."""
    import os
    import sys
    for folder in FREECAD_FOLDERS:
        if os.path.isdir(folder) and folder not in sys.path:
            sys.path.append(folder)
    import FreeCAD  # before Part, as FreeCAD's modules need
    return FreeCAD


def preload_scripted_modules():
    """Imports the modules of the scripted objects a document may hold, before it opens.
    FreeCAD restores a scripted object's proxy from its module; under /usr/bin/python3,
    FreeCAD 1.0 restores an Assembly's joints without their proxy (None) unless
    JointObject is imported already. freecadcmd and the GUI import it themselves."""
    freecad_on_path()
    try:
        import JointObject  # noqa: F401 - for the restore to find it
    except ImportError:
        pass  # FreeCAD 0.20: no Assembly workbench


def assembly_utilities():
    """FreeCAD 1.0's UtilsAssembly module (the Assembly workbench's own geometry of
    joints), or None on a FreeCAD without it (0.20)."""
    try:
        freecad_on_path()
        import UtilsAssembly
    except ImportError:
        return None
    return UtilsAssembly


def has_assembly_workbench():
    """Whether this FreeCAD has the Assembly workbench (1.0 and later)."""
    return assembly_utilities() is not None
