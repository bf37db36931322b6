# Documents saved before the objects/ layout name clearance.feature.ClearancePair as their proxy: they still open.
from .objects.clearance import ClearancePair  # noqa: F401
