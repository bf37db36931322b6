"""Prints what Clearance makes of CAD files: per face (--faces) or per model."""

import argparse
import os
import sys

import clearance
from clearance import report


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("files", nargs="+")
    ap.add_argument("--faces", action="store_true", help="list every face, not only the model line")
    ap.add_argument("--root", default=None, help="print paths relative to this folder")
    args = ap.parse_args()

    rows, failed = [], 0
    for path in args.files:
        name = os.path.relpath(path, args.root) if args.root else os.path.basename(path)
        try:
            summary = clearance.describe(path)
        except (clearance.InputError, OSError) as exc:
            print(f"{name}: error: {exc}")
            failed += 1
            continue
        if args.faces:
            print(f"\n{name}: {summary['face_count']} faces, {summary['edge_count']} edges, "
                  f"size {summary['size']:.4g}")
            print(report.face_table(summary))
        rows.append(report.model_line(name, summary))
        failed += len(summary["failed"])
    print()
    print(report.MODEL_HEADER)
    print("\n".join(rows))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
