"""What an analysis measures: the parts of a document or a selection, and the
pairs of them left once exclusions and components are applied."""

from .core import InputError
from .document import component_names, named_by
from .document import parts as document_parts
from .options import split_exclusions


def parts(source, include_hidden=False):
    """The parts of a document or of a selection (clearance.document.parts).
    Raises clearance.InputError naming every object the walk could not
    evaluate (a broken link, a shape FreeCAD cannot make): no part goes
    missing without a word."""
    errors = []
    found = document_parts(source, include_hidden, errors)
    if errors:
        raise InputError("clearance: " + "; ".join(f"{name}: {why}" for name, why in errors))
    return found


def pairs_to_check(objects, against=None, exclude=(), components=False):
    """The (a, b) part pairs an analysis measures, exclusions applied. exclude:
    globs on part names, objects, and 2-tuples or Exclusions of them (a pair left out).
    components: only pairs between different top-level components (a
    sub-assembly is one component; clearance.document.component_names)."""
    singles, pairs_out = split_exclusions(exclude)

    def kept(ps):
        return [p for p in ps if not any(named_by(p, e) for e in singles)]

    objects = kept(objects)
    if against is None:
        pairs = [(objects[i], objects[j]) for i in range(len(objects)) for j in range(i + 1, len(objects))]
    else:
        chosen = {p.where for p in objects}  # by their place in the tree: names of two walks may differ (#N)
        others = [p for p in kept(against) if p.where not in chosen]
        pairs = [(a, b) for a in objects for b in others]
    if components:
        everyone = objects + (others if against is not None else [])
        of = dict(zip((p.where for p in everyone), component_names(everyone)))
        pairs = [(a, b) for a, b in pairs if of[a.where] != of[b.where]]

    def skipped(a, b):
        return any((named_by(a, x) and named_by(b, y)) or (named_by(a, y) and named_by(b, x))
                   for x, y in pairs_out)
    return [(a, b) for a, b in pairs if not skipped(a, b)]
