"""A sweep's profile as a picture: the certified band [lower, upper] of the distance at
each queried parameter, the minimum, the minimum clearance and the first parameter
below it marked. matplotlib's Agg backend, no GUI toolkit: the sweep panel shows the
PNG and maps a click back to a parameter (ProfilePicture.parameter_at)."""

import io


class ProfilePicture:
    """render()'s result: the PNG's bytes, its size in pixels, and where the plot's
    axes lie in it, to turn a click's x into a parameter."""

    def __init__(self, png, width, height, left, right, t_range):
        self.png, self.width, self.height = png, width, height
        self._left, self._right, self._t = left, right, t_range

    def parameter_at(self, x):
        """The parameter under pixel column x (clamped to the range), or None outside the axes."""
        if not self._left <= x <= self._right:
            return None
        f = (x - self._left) / (self._right - self._left)
        return self._t[0] + f * (self._t[1] - self._t[0])


def render(t, lower, upper, minimum_clearance=None, first_below=None, at=None, marker=None, unit="deg",
           size=(560, 300), dpi=100):
    """The profile as a ProfilePicture: lists t, lower, upper (in order of t);
    marker: a parameter to show (the part's position in the panel)."""
    import matplotlib
    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    fig = Figure(figsize=(size[0] / dpi, size[1] / dpi), dpi=dpi)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(111)
    ax.fill_between(t, lower, upper, color="#3d7ab8", alpha=0.35, linewidth=0, label="certified [lower, upper]")
    ax.plot(t, upper, color="#1c3d5e", linewidth=1)
    if minimum_clearance is not None and minimum_clearance > 0:
        ax.axhline(minimum_clearance, color="#e07a10", linestyle="--", linewidth=1, label="minimum clearance")
    if at is not None and t:
        best = min(range(len(t)), key=lambda k: upper[k])
        ax.plot([at], [upper[best]], "o", color="#2da02d", label=f"minimum {upper[best]:.4g} at {at:.4g} {unit}")
    if first_below:
        ax.axvspan(first_below[0], first_below[1], color="#e01a1a", alpha=0.5)
        ax.axvline(first_below[0], color="#e01a1a", linewidth=1.5, label=f"first below at {first_below[0]:.5g} {unit}")
    if marker is not None:
        ax.axvline(marker, color="#555555", linewidth=1, linestyle=":")
    if t:
        ax.set_xlim(min(t), max(t))
    ax.set_ylim(bottom=0)
    ax.set_xlabel(f"parameter ({unit})")
    ax.set_ylabel("distance (mm)")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi)
    box = ax.get_position()  # figure fractions
    width, height = fig.canvas.get_width_height()
    return ProfilePicture(buffer.getvalue(), width, height, box.x0 * width, box.x1 * width,
                          ax.get_xlim() if t else (0.0, 1.0))
