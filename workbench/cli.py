"""clearance-check: certified clearance of CAD files, headless.

  clearance-check A B              two STEP/IGES/BREP files, each one body
  clearance-check FILE             every pair of solids in one file
  clearance-check ASSEMBLY.FCStd   every pair of solids in a FreeCAD document

Exit status: 0 when every pair meets --min-clearance (and none interferes),
1 when one does not, 2 on an error.
"""

import argparse
import json
import os
import sys
import time

EXIT_OK, EXIT_VIOLATION, EXIT_ERROR = 0, 1, 2


def _bodies_from_fcstd(path, device):
    sys.path.append("/usr/lib/freecad/lib")
    import FreeCAD  # noqa: F401  (before Part)
    import Part
    from . import api
    doc = FreeCAD.openDocument(path)
    try:
        from .analysis import parts
        return [(obj.Label, api._core.prepare_brep(Part.getShape(obj).exportBrepToString(), {"device": device}))
                for obj in parts(doc) if Part.getShape(obj).Solids]
    finally:
        FreeCAD.closeDocument(doc.Name)


def _bodies(files, device):
    from . import api
    if len(files) == 1 and files[0].lower().endswith(".fcstd"):
        return _bodies_from_fcstd(files[0], device)
    if len(files) == 1:
        solids = api._core.prepare_solids_file(files[0], {"device": device})
        name = os.path.basename(files[0])
        return [(f"{name}#solid{i + 1}", s) for i, s in enumerate(solids)]
    return [(os.path.basename(f), api._core.prepare_file(f, {"device": device})) for f in files]


def main(argv=None):
    ap = argparse.ArgumentParser(prog="clearance-check", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="+", metavar="FILE", help="STEP/IGES/BREP files, or one FCStd document")
    ap.add_argument("--tolerance", type=float, default=1e-6, metavar="REL",
                    help="certified tolerance relative to the pair's size (default 1e-6)")
    ap.add_argument("--absolute-tolerance", type=float, default=None, metavar="ABS",
                    help="certified tolerance in model units (overrides --tolerance)")
    ap.add_argument("--min-clearance", type=float, default=0.0, metavar="X",
                    help="smallest acceptable distance; a pair whose certified lower bound is below fails")
    ap.add_argument("--json", action="store_true", help="print JSON instead of a table")
    ap.add_argument("--device", default=None, help="compute device: cpu, opencl, opencl:N or part of a name")
    args = ap.parse_args(argv)

    try:
        from . import api
        from .settings import passes
        if len(args.files) > 2:
            raise api.InputError("give two files, one file with several solids, or one FCStd document")
        for f in args.files:
            if not os.path.isfile(f):
                raise FileNotFoundError(f"no such file: {f}")
        bodies = _bodies(args.files, args.device)
        if len(bodies) < 2:
            raise api.InputError(f"{args.files[0]}: needs at least two solids to check, found {len(bodies)}")
        request = {"tolerance": args.absolute_tolerance, "relative_tolerance": args.tolerance}
        rows = []
        for i in range(len(bodies)):
            for j in range(i + 1, len(bodies)):
                t0 = time.perf_counter()
                r = api.Result(api._core.distance(bodies[i][1], bodies[j][1], request, False))
                ok = passes(r.status, r.lower, args.min_clearance)
                rows.append({"a": bodies[i][0], "b": bodies[j][0], "ok": ok, "seconds": time.perf_counter() - t0,
                             **r.as_dict()})
    except (OSError, ValueError, RuntimeError) as exc:
        print(f"clearance-check: error: {exc}", file=sys.stderr)
        return EXIT_ERROR

    rows.sort(key=lambda r: r["distance"])
    failed = [r for r in rows if not r["ok"]]
    if args.json:
        print(json.dumps({"min_clearance": args.min_clearance, "pairs": rows, "failed": len(failed)}, indent=2))
    else:
        print(f"{'pair':<44} {'distance':>12} {'certified interval':>29} {'status':<12} {'elements':<18} {'s':>6}  result")
        for r in rows:
            interval = f"[{r['lower']:.6g}, {r['upper']:.6g}]"
            elements = f"{r['element1']}/{r['element2']}"
            note = "" if r["tolerance_reached"] else f" ({r['stop_reason']})"
            print(f"{r['a'] + ' - ' + r['b']:<44} {r['distance']:12.6g} {interval:>29} {r['status']:<12} "
                  f"{elements:<18} {r['seconds']:6.2f}  {'ok' if r['ok'] else 'FAIL'}{note}")
        for r in rows:
            for w in r["warnings"]:
                print(f"warning: {r['a']} - {r['b']}: {w}")
        print(f"{len(rows)} pairs, {len(failed)} below the minimum clearance {args.min_clearance:g} or interfering")
    return EXIT_VIOLATION if failed else EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
