"""What the workbench's proxies share, and the Type names by which code finds
their objects. FreeCAD-free, so that clearance.document's walk (imported by
plain python3 too) can tell a Clearance object from a part.

FreeCAD keeps a proxy's module and class name in the document and nothing else
of it (dumps returns None): an object is its properties. A file written by an
older version may lack a property this one knows: ensure_properties adds it,
when the object is made and when its document is restored."""

CLEARANCE = "Clearance::Pair"  # a Clearance object: objects.clearance.ClearancePair
ANALYSIS_GROUP = "Clearance::Analysis"  # the analysis group: objects.analysis_group.AnalysisGroup
SWEEP = "Clearance::Sweep"  # a Clearance sweep: objects.sweep.ClearanceSweep


def read_property(obj, name):
    """Property `name` of obj. FreeCAD's attribute getters keep about 80 bytes each time
    they return a Quantity, Vector or Placement (0.20 and 1.0; getPropertyByName does
    not): a Clearance object recomputed while a part is dragged reads its inputs
    thousands of times."""
    return obj.getPropertyByName(name)


def type_of(obj):
    """The Type of obj's proxy (CLEARANCE, ANALYSIS_GROUP, SWEEP), None for any other object."""
    return getattr(getattr(obj, "Proxy", None), "Type", None)


def is_clearance(obj):
    return type_of(obj) == CLEARANCE


class Stateless:
    """A proxy or view provider that FreeCAD stores with the document as its
    module and class name only: nothing beyond the object's properties."""

    def dumps(self):
        return None

    def loads(self, state):
        return None

    __getstate__ = dumps
    __setstate__ = loads


def follow_placements():
    """Clearance objects and sweeps follow placements the Assembly solver sets (observers/follow.py)."""
    from ..observers import follow
    follow.start()


class Proxy(Stateless):
    """Base of the proxies: Type, no state of its own in the file, property upkeep."""

    Type = None

    def __init__(self, fp):
        fp.Proxy = self
        self.ensure_properties(fp)
        follow_placements()

    def ensure_properties(self, fp):
        """Adds any property this version knows and the object lacks (older files)."""
        raise NotImplementedError

    @staticmethod
    def add_property(fp, kind, name, group, tip):
        """Adds the property if fp lacks it; True when it did (the caller then gives its default)."""
        if name in fp.PropertiesList:
            return False
        fp.addProperty(kind, name, group, tip)
        return True

    def onDocumentRestored(self, fp):
        self.ensure_properties(fp)
        follow_placements()
