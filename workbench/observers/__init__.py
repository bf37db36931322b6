"""Document observers: live updates of Clearance objects while parts move (GUI only)."""
