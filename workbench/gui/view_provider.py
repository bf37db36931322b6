# Documents saved before the viewproviders/ layout name clearance.gui.view_provider.ViewProviderClearance: they still open.
from ..viewproviders.clearance import ViewProviderClearance  # noqa: F401
