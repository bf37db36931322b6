"""Plain-text tables of clearance results, for the console and the CLI."""


def face_table(summary):
    """The per-face table of describe(): one line per face, failures last."""
    lines = [f"{'face':>8}  {'surface':<10} {'degree':>6} {'poles':>9} {'rational':>8} "
             f"{'loops':>5} {'trim dev':>9} {'conv dev':>9}"]
    for f in summary["faces"]:
        lines.append(
            f"{f['name']:>8}  {f['surface_type']:<10} {'%dx%d' % f['degree']:>6} "
            f"{'%dx%d' % f['poles']:>9} {'yes' if f['rational'] else 'no':>8} "
            f"{f['trim_loops']:>5} {f['trim_deviation']:9.1e} {f['conversion_deviation']:9.1e}")
    for f in summary["failed"]:
        lines.append(f"{f['name']:>8}  NOT CONVERTED: {f['reason']}")
    return "\n".join(lines)


def model_line(name, summary):
    """One line: model, faces, converted faces, max deviation (absolute and relative)."""
    size = summary["size"] or 1.0
    converted = sum(1 for f in summary["faces"] if f["name"].startswith("Face"))  # free edges are not faces
    return (f"{name:<40} {summary['face_count']:>6} {converted:>9} "
            f"{summary['max_deviation']:>12.2e} {summary['max_deviation'] / size:>12.2e}")


MODEL_HEADER = f"{'model':<40} {'faces':>6} {'converted':>9} {'max dev':>12} {'dev/size':>12}"
