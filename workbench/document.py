"""The parts of a FreeCAD document: what every entry point measures.

A *part* is a leaf that bears a solid, placed in the document:
- a Part feature (any object with a shape of its own that is not a container);
- a PartDesign body (its Tip's shape; the features inside a body are never parts);
- each element of a link array;
- a link (in the document or to another document, through link chains) to any of these;
- each solid of a plain Part::Feature whose shape is a compound of several solids
  (FreeCAD's merged STEP import).

Containers (App::Part, App::LinkGroup, groups, links to them) are never parts:
they are walked, and their placements carry down to what they hold. The walk
asks FreeCAD itself for each level's children (`getSubObjects`) and for the
accumulated placement of a path (`Part.getShape(top, "A.B.C.")`), so App::Part
nests, link groups, link chains and arrays are placed exactly as FreeCAD shows
them.

A part is named by its label path from the top of the document:
`Assembly/SubAsm/Box1`, `Bolts[2]`, `as1/rod-assembly/nut001[1]`,
`Import/Solid3`. Hidden objects (a hidden object, or one inside a hidden
container) are left out unless asked for; hidden link sources and prototypes
(objects that links show elsewhere) are always left out.

Parts that are one shape in their own frames (instances: array elements,
links to one source, STEP instances of one product) are told by `instances`,
so that a check prepares that shape once and places it per instance.
"""

import fnmatch

from .freecad_versions import ATTACHMENT_SUPPORT
from .objects.base import ANALYSIS_GROUP, SWEEP, is_clearance, type_of

# Types whose objects hold other objects and are walked, never measured.
CONTAINER_TYPES = ("App::Part", "App::LinkGroup", "App::DocumentObjectGroup", "App::Origin")
LINK_TYPES = ("App::Link", "App::LinkElement", "App::LinkPython")


class DocumentPart:
    """One part of a document.

    name: the label path (`Assembly/SubAsm/Box1`, `Bolts[2]`); top, subname:
    where FreeCAD finds it (`Part.getShape(top, subname)` is its global shape;
    subname '' when top is the part itself); obj: the object whose shape is
    measured (the Body, the Part feature, the compound's holder); solid: the
    index of its solid in obj's compound, or None; shape: the local shape
    (placement cleared); placement: its global FreeCAD.Placement; chain: the
    objects whose placement moves it (top, containers, links, arrays, obj)."""

    __slots__ = ("name", "top", "subname", "obj", "solid", "shape", "placement", "chain", "_brep_text")

    def __init__(self, name, top, subname, obj, solid, shape, placement, chain):
        self.name, self.top, self.subname, self.obj, self.solid = name, top, subname, obj, solid
        self.shape, self.placement, self.chain = shape, placement, chain
        self._brep_text = None

    @property
    def Name(self):  # noqa: N802 - read like a document object's, by the tables and exclusions
        return self.name

    Label = Name

    def _brep(self):
        if self._brep_text is None:
            self._brep_text = self.shape.exportBrepToString()
        return self._brep_text

    def same_shape(self, other):
        """Whether two parts are one shape in their own frames (instances): one OCCT
        shape, or the same geometry written alike (STEP instances imported as copies)."""
        a, b = self.shape, other.shape
        if a.ShapeType != b.ShapeType or len(a.Faces) != len(b.Faces) or len(a.Edges) != len(b.Edges):
            return False
        return (a.isPartner(b) and a.Orientation == b.Orientation) or self._brep() == other._brep()

    def link(self):
        """This part as a PropertyLinkSub value: (top, [subname]), (top, []), or for a
        solid of a merged compound (top, [subname + 'SolidN']) (see element_shape)."""
        if self.solid is not None:
            return (self.top, [f"{self.subname}Solid{self.solid + 1}"])
        return (self.top, [self.subname]) if self.subname else (self.top, [])

    @property
    def where(self):
        """What tells this part from every other: its path, and its solid."""
        return (self.top.FullName, self.subname, self.solid)

    def global_shape(self):
        """The part where the document shows it (a handle on the same OCCT shape)."""
        import Part
        s = Part.Shape(self.shape)
        s.Placement = self.placement
        return s

    def __repr__(self):
        return f"<clearance.DocumentPart {self.name}>"


def is_container(obj):
    return any(obj.isDerivedFrom(t) for t in CONTAINER_TYPES)


def is_link(obj):
    return any(obj.isDerivedFrom(t) for t in LINK_TYPES)


# Link properties through which a feature refers to an object without consuming it: an
# attachment (a sketch on a face, a binder) leaves the object in the tree where it was.
_NOT_CONSUMING = {*ATTACHMENT_SUPPORT, "ExpressionEngine"}


def _linked(value):
    """The document objects a link property's value names (an object, a list, (object, subs) pairs)."""
    if value is None:
        return []
    if hasattr(value, "TypeId"):
        return [value]
    if isinstance(value, (list, tuple)):
        if len(value) == 2 and hasattr(value[0], "TypeId") and isinstance(value[1], (str, list, tuple)) \
                and not (isinstance(value[1], (list, tuple)) and value[1] and hasattr(value[1][0], "TypeId")):
            return [value[0]]
        return [o for v in value for o in _linked(v)]
    return []


def _consumes(feature, obj):
    """Whether a shape feature takes obj as an input of its shape (a Cut its base and
    tool, a mirror its source), not through an attachment or an expression."""
    for prop in feature.PropertiesList:
        if prop in _NOT_CONSUMING or "Link" not in feature.getTypeIdOfProperty(prop):
            continue
        try:
            if any(o is obj or getattr(o, "FullName", None) == obj.FullName for o in _linked(getattr(feature, prop))):
                return True
        except Exception:  # noqa: BLE001 - a property that cannot be read holds nothing
            continue
    return False


def _holds(parent, obj):
    """Whether `parent` holds obj in the tree (so obj is walked from parent, not on
    its own): groups, App::Parts and bodies their Group (and Origin), link groups
    and arrays their elements, a shape feature the inputs it consumes (a Cut its
    base and tool). A link only shows its target; a sketch attached to a face,
    an expression, a Clearance object or sweep or a spreadsheet only refers to it."""
    if is_clearance(parent) or type_of(parent) in (ANALYSIS_GROUP, SWEEP):
        return False
    if is_link(parent) or parent.isDerivedFrom("App::LinkGroup"):
        return obj in (getattr(parent, "ElementList", None) or [])
    if obj in (getattr(parent, "Group", None) or []) or obj is getattr(parent, "Origin", None):
        return True
    return parent.isDerivedFrom("Part::Feature") and _consumes(parent, obj)


def top_objects(doc):
    """The document's top-level objects, in document order."""
    return [o for o in doc.Objects if not any(_holds(p, o) for p in o.InList)]


def _link_sources(doc):
    """Objects that links show elsewhere (their sources, prototypes of imports)."""
    out = set()
    for o in doc.Objects:
        if is_link(o):
            target = o.getLinkedObject(False)
            if target is not None and target is not o:
                out.add(target.FullName)
    return out


def _child_visible(parent, child_name, child):
    """A child's visibility as its parent shows it (a link group's or array's own
    list of visible elements, else the child's Visibility)."""
    v = parent.isElementVisible(child_name) if hasattr(parent, "isElementVisible") else -1
    return bool(getattr(child, "Visibility", True)) if v < 0 else bool(v)


def _target(obj):
    """What a link shows, through link chains (obj itself when it is no link)."""
    if is_link(obj):
        t = obj.getLinkedObject(True)
        return t if t is not None else obj
    return obj


def _is_part(target):
    if target.isDerivedFrom("PartDesign::Body"):
        return True
    shape = getattr(target, "Shape", None)
    return shape is not None and not shape.isNull() and bool(shape.Faces)


def _merged_compound(target):
    """A plain Part::Feature holding several solids (a merged import): its solids are parts."""
    return target.TypeId == "Part::Feature" and len(target.Shape.Solids) > 1


def split_placement(shape):
    """(local shape, placement) of a global shape: the placement taken off."""
    import FreeCAD
    placement = shape.Placement
    shape.Placement = FreeCAD.Placement()
    return shape, placement


class _Walk:
    """One walk over the tree: the parts found, and what could not be evaluated."""

    def __init__(self, include_hidden, sources):
        self.include_hidden, self.sources, self.parts, self.errors = include_hidden, sources, [], []

    def node(self, top, subname, obj, path, chain):
        """The parts at (top, subname), where FreeCAD resolves obj."""
        if is_link(obj) and obj.getLinkedObject(True) in (None, obj) and not getattr(obj, "ElementCount", 0):
            self.errors.append(("/".join(path), "its linked object is missing (a moved or deleted source)"))
            return
        target = _target(obj)
        array = is_link(obj) and getattr(obj, "ElementCount", 0) > 0
        if array or is_container(target):
            owner = obj if array else target
            for child_sub in owner.getSubObjects():
                name = child_sub.rstrip(".")
                child = top.getSubObject(subname + child_sub, retType=1)
                if child is None:
                    self.errors.append(("/".join(path + [name]), "FreeCAD cannot resolve it"))
                    continue
                if array:
                    child_path = path[:-1] + [f"{path[-1]}[{name}]"]
                    own = child
                else:
                    own = owner.Document.getObject(name) or child
                    child_path = path + [own.Label]
                    # Walked from whatever holds it inside the container (a group's member, a Cut's tool).
                    above = {c.FullName for c in chain} | {owner.FullName}
                    if any(p.FullName not in above and p.Document.Name == own.Document.Name and _holds(p, own)
                           for p in own.InList):
                        continue
                visible = _child_visible(owner, name, child)
                if not visible and (not self.include_hidden or own.FullName in self.sources):
                    continue
                self.node(top, subname + child_sub, own, child_path, chain + [own])
            return
        if target.isDerivedFrom("App::OriginFeature") or not _is_part(target):
            return
        try:
            import Part
            whole = Part.getShape(top, subname) if subname else Part.getShape(top)
        except Exception as exc:  # noqa: BLE001 - named, the walk goes on
            self.errors.append(("/".join(path), str(exc)))
            return
        if whole.isNull() or not whole.Faces:
            return
        if _merged_compound(target):
            for i, solid in enumerate(whole.Solids):
                local, placement = split_placement(solid)
                self.parts.append(DocumentPart("/".join(path + [f"Solid{i + 1}"]), top, subname, target, i, local,
                                               placement, chain))
            return
        local, placement = split_placement(whole)
        self.parts.append(DocumentPart("/".join(path), top, subname, target, None, local, placement, chain))


def _tree_holder(obj):
    """The container, link group or body that holds obj in the tree, or None."""
    for p in obj.InList:
        if _holds(p, obj) and (is_container(p) or p.isDerivedFrom("PartDesign::Body")):
            return p
    return None


def _path_to(obj):
    """(top, subname, labels, chain) of obj's own place in the tree."""
    chain = [obj]
    while True:
        holder = _tree_holder(chain[0])
        if holder is None or holder in chain:
            break
        chain.insert(0, holder)
    top = chain[0]
    subname = "".join(o.Name + "." for o in chain[1:])
    return top, subname, [o.Label for o in chain], chain


def _visible_along(chain):
    if not getattr(chain[0], "Visibility", True):
        return False
    return all(_child_visible(parent, child.Name, child) for parent, child in zip(chain, chain[1:]))


def parts(source, include_hidden=False, errors=None):
    """The parts (DocumentPart, in tree order) of a document, or of some of its
    objects (a selection: each object's parts, at its place in the document;
    an object inside a container also given is not walked twice). An object
    that is itself a part gives itself. Hidden objects are left out unless
    include_hidden; hidden link sources always. Objects the walk cannot
    evaluate are added to `errors` (a list of (name, reason)) when given."""
    if hasattr(source, "Objects") and not isinstance(source, (list, tuple)):
        doc, objects = source, None
    else:
        objects = [o for o in source if hasattr(o, "TypeId")]
        doc = objects[0].Document if objects else None
        if doc is not None and {o.Name for o in objects} >= {o.Name for o in doc.Objects}:
            objects = None  # the whole document
    if doc is None:
        return []
    sources = _link_sources(doc)
    walk = _Walk(include_hidden, sources)
    if objects is None:
        starts = [(o, "", [o.Label], [o]) for o in top_objects(doc)]
    else:
        given = {o.Name for o in objects}
        starts = []
        for obj in objects:
            top, subname, labels, chain = _path_to(obj)
            if not is_clearance(obj) and not any(o.Name in given for o in chain[:-1]):
                starts.append((obj, subname, labels, chain))
    for obj, subname, labels, chain in starts:
        hidden = not _visible_along(chain)
        if hidden and (not include_hidden or obj.FullName in sources):
            continue
        top = chain[0]
        walk.node(top, subname, obj, labels, chain)
    if errors is not None:
        errors.extend(walk.errors)
    # A part reached twice (a selection holding an object and its container) counts once;
    # two parts that share a label path (labels need not be unique) are told apart by "#N".
    seen, names, out = set(), {}, []
    for p in walk.parts:
        if p.where in seen:
            continue
        seen.add(p.where)
        n = names[p.name] = names.get(p.name, 0) + 1
        if n > 1:
            p.name = f"{p.name}#{n}"
        out.append(p)
    return out


def instances(parts):
    """For each part, the index of the first part that is the same shape (its own
    index when none before is): the parts that can share one preparation."""
    firsts, out = [], []
    for p in parts:
        k = next((i for i in firsts if parts[i].same_shape(p)), None)
        if k is None:
            firsts.append(len(out))
            k = len(out)
        out.append(k)
    return out


def matches(name, patterns):
    """Whether a part's name matches one of the glob patterns (on the whole path or its last label)."""
    leaf = name.rsplit("/", 1)[-1]
    return any(fnmatch.fnmatchcase(name, p) or fnmatch.fnmatchcase(leaf, p) for p in patterns)


def named_by(part, spec):
    """Whether `spec` names the part: a glob on its name (label path, or its last
    label), or an object on its path (the object itself, its Name or its Label:
    a container names every part in it)."""
    if not isinstance(spec, str):
        name = getattr(spec, "Name", None)
        return any(o is spec or (name is not None and o.Name == name) for o in part.chain)
    return matches(part.name, [spec]) or any(spec in (o.Name, o.Label) for o in part.chain)


def is_fastener_object(obj):
    """An object of the Fasteners workbench (its proxy an FSBaseObject), or one
    given a true boolean property `Fastener`."""
    if getattr(obj, "Fastener", False) is True:
        return True
    proxy = getattr(obj, "Proxy", None)
    return proxy is not None and any(c.__name__ == "FSBaseObject" for c in type(proxy).__mro__)


def is_fastener(part, specs):
    """Whether the part is a fastener by `specs`: globs or objects as named_by, and
    "auto" for the Fasteners workbench's objects and objects with a true `Fastener` property."""
    return any(any(is_fastener_object(o) for o in part.chain) if spec == "auto" else named_by(part, spec)
               for spec in specs or ())


def component_names(parts):
    """The top-level component of each part (by name, in order): the first label
    below the path all the parts share (the assembly's children, or the
    document's top objects), so that a sub-assembly is one component."""
    paths = [p.name.split("/") for p in parts]
    common = 0
    while all(len(x) > common + 1 for x in paths) and len({x[common] for x in paths}) == 1:
        common += 1
    return ["/".join(x[:common + 1]) for x in paths]


def element_shape(shape, name):
    """A sub-element of a shape by FreeCAD's name (FaceN, EdgeN, VertexN), and SolidN
    (the N-th solid, in the order of shape.Solids), which FreeCAD does not name."""
    if name.startswith("Solid") and name[5:].isdigit():
        k = int(name[5:])
        if not 1 <= k <= len(shape.Solids):
            raise ValueError(f"no {name} (the shape has {len(shape.Solids)} solids)")
        return shape.Solids[k - 1]
    return shape.getElement(name)


def _global(top, path):
    """The global shape at a path from top: an object ('A.B.'), or an element of it ('A.B.Face3', 'A.Solid2')."""
    import Part
    cut = path.rfind(".") + 1
    prefix, name = path[:cut], path[cut:]
    if name.startswith("Solid"):
        return element_shape(Part.getShape(top, prefix) if prefix else Part.getShape(top), name)
    if not path:
        return Part.getShape(top)
    return Part.getShape(top, path, needSubElement=True) if name else Part.getShape(top, path)


def placed(obj, subs=()):
    """The global shape of a document object, or of its elements (['Face3'],
    ['Solid2'], or paths such as 'SubAsm.Box1.Face3' from obj), wherever obj
    sits in the document: placements of its containers and links applied."""
    import Part
    top, subname, _, _ = _path_to(obj)
    subs = [s for s in (subs or ()) if s]
    if not subs:
        return _global(top, subname)
    shapes = [_global(top, subname + s) for s in subs]
    return shapes[0] if len(shapes) == 1 else Part.Compound(shapes)


def chain_of(obj, subs=()):
    """The objects whose placement moves obj (or its elements given by paths):
    its containers up to the top, and the links, arrays and containers along the paths."""
    top, subname, _, chain = _path_to(obj)
    out = {o.Name: o for o in chain}
    for s in subs or ():
        path = subname + s[:s.rfind(".") + 1]
        walked = ""
        for name in [x for x in path.split(".") if x]:
            walked += name + "."
            o = top.getSubObject(walked, retType=1)
            if o is not None and o.Document.Name == obj.Document.Name:
                out[o.Name] = o
            named = obj.Document.getObject(name)
            if named is not None:
                out[named.Name] = named
    for o in list(out.values()):  # a link's targets along its chain
        while is_link(o):
            t = o.getLinkedObject(False)
            if t is None or t is o or t.Name in out:
                break
            if t.Document.Name == obj.Document.Name:
                out[t.Name] = t
            o = t
    return list(out.values())
