"""Document observers: Clearance objects and sweeps follow placements set outside a
recompute (follow.py, headless too), and live updates while parts move (live.py, GUI only)."""

