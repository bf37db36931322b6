"""The values an analysis passes around, typed: an Exclusion (a pair of parts
left out), Kept (which Clearance objects keep_in_document makes), and the
options of a preparation (PrepareOptions) and of a pair's query (QueryOptions).
Text and dicts only where they leave the package: the analysis group's
Exclusions property keeps its "A|B" strings (Exclusion.parse / format), the
core's prepare_* take a dict (PrepareOptions.as_core). Plain Python, no
FreeCAD and no compiled library: documents naming the analysis open without them."""

import dataclasses
import enum
from dataclasses import dataclass

PAIR_SEPARATOR = "|"  # a stored pair exclusion: "Name1|Name2"


def name_of(x):
    """A part's name as an exclusion stores it: a string itself, an object its Name."""
    return x if isinstance(x, str) else getattr(x, "Name", str(x))


@dataclass(frozen=True, eq=False)
class Exclusion:
    """A pair of parts left out of an analysis, unordered: Exclusion("A", "B")
    equals Exclusion("B", "A"). Each side is what analyze's exclude takes: a glob
    on part names, a name, or a document object (compared by its Name)."""
    first: object
    second: object

    @classmethod
    def of(cls, spec):
        """The Exclusion a 2-tuple (or list, or Exclusion) names; None for anything
        else (a single glob or object, excluded on its own)."""
        if isinstance(spec, cls):
            return spec
        if isinstance(spec, (tuple, list)) and len(spec) == 2:
            return cls(spec[0], spec[1])
        return None

    @classmethod
    def parse(cls, text):
        """From the stored form: "A|B" is a pair; "A" (no separator) is no pair
        and stays its string (a single exclusion)."""
        if PAIR_SEPARATOR in text:
            return cls(*text.split(PAIR_SEPARATOR, 1))
        return text

    def format(self):
        """The stored form, "A|B" (objects by their Name)."""
        return f"{name_of(self.first)}{PAIR_SEPARATOR}{name_of(self.second)}"

    __str__ = format

    def __iter__(self):  # x, y = exclusion
        return iter((self.first, self.second))

    def as_tuple(self):
        """The pair as analyze's exclude takes it from a user: (a, b)."""
        return (self.first, self.second)

    def _key(self):
        return frozenset((name_of(self.first), name_of(self.second)))

    def __eq__(self, other):
        if not isinstance(other, Exclusion):
            return NotImplemented
        return self._key() == other._key()

    def __hash__(self):
        return hash(self._key())


def split_exclusions(exclude):
    """(singles, pairs) of analyze's exclude: the globs and objects excluded on
    their own, and the Exclusions (its 2-tuples)."""
    singles, pairs = [], []
    for e in exclude or ():
        pair = Exclusion.of(e)
        if pair is None:
            singles.append(e)
        else:
            pairs.append(pair)
    return singles, pairs


def format_exclusion(e):
    """One exclusion in its stored form: a pair "A|B", a single its name."""
    pair = Exclusion.of(e)
    return pair.format() if pair is not None else name_of(e)


class Kept(enum.StrEnum):
    """Which pairs keep_in_document gives a Clearance object: every measured
    pair, only the failing ones, or none. A StrEnum: the words "measured",
    "failing" and "none" are the same values."""
    measured = "measured"
    failing = "failing"
    none = "none"

    def keeps(self, pair_result):
        """Whether a measured pair gets a Clearance object."""
        return self is Kept.measured or (self is Kept.failing and not pair_result.passes)


@dataclass(frozen=True)
class PrepareOptions:
    """How a shape is prepared (clearance.prepare): the compute device, the
    deviation target and the memory budget in MiB; None: the core's default."""
    device: str | None = None
    deviation_target: float | None = None
    memory_budget_mb: float | None = None

    def as_core(self):
        """The dict _core.prepare_brep / prepare_file / Shape.prepare take."""
        return dataclasses.asdict(self)


@dataclass(frozen=True)
class QueryOptions:
    """What every pair's query of an analysis is asked with (clearance.distance's
    keyword arguments): tolerances, the time limit per pair, the memory budget
    in MiB and cancel() (polled by the query; None when not polled there)."""
    tolerance: float | None = None
    relative_tolerance: float | None = None
    time_limit: float | None = None
    memory_budget_mb: float | None = None
    cancel: object = None
    depth: bool = False  # interfering solids: their certified translation depth (clearance.distance)
    overlap: bool = False  # interfering or nested solids: their common volume (clearance.distance)

    @classmethod
    def of(cls, request):
        """QueryOptions from a QueryOptions, a dict of these keywords, or None."""
        if isinstance(request, cls):
            return request
        return cls(**dict(request or {}))

    def without_cancel(self):
        """The same without cancel: what travels to other processes (a callable stays here)."""
        return dataclasses.replace(self, cancel=None)

    def as_kwargs(self):
        """clearance.distance's keyword arguments, every one (None as given)."""
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}
