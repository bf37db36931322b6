"""clearance-check: certified clearance of CAD files, headless.

  clearance-check A B [C ...]      STEP/IGES/BREP files: every solid of each is a part
  clearance-check FILE             every pair of solids in one file (STEP: named by their
                                   products, e.g. as1/rod-assembly/nut[1])
  clearance-check FOLDER           every STEP/IGES/BREP file in it
  clearance-check ASSEMBLY.FCStd   every pair of parts in a FreeCAD document
  clearance-check FILE --sweep PART --rotate X,Y,Z:DX,DY,DZ:START:END
                                   PART turned through a range against every other part,
                                   each pair's minimum over the whole range certified
                                   (also --translate, --screw, --path)

Parts whose boxes lie at least --min-clearance apart pass without a query
(their gap is a certified lower bound: "boxes apart"); the others are decided
at the minimum clearance, and the failing ones measured to the tolerance.
--all-distances measures every pair instead. A pair whose interval met the
tolerance around the minimum passes, at the limit.

Exit status: 0 when every pair meets --min-clearance (and none interferes),
1 when one does not, 2 on an error (pairs that could not be measured included).
"""

import argparse
import contextlib
import json
import os
import sys
import time
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass

from . import api, cli_sweep, cluster
from .document import component_names, instances, is_fastener, matches
from .freecad_versions import freecad_on_path, preload_scripted_modules
from .exports import write_junit
from .html_report import write_report
from .options import PrepareOptions, QueryOptions
from .pairs import check, distance_shown, instance_items, near_pairs, pair_row
from .result import depth_text
from .selection import parts
from .shapes import placement_motion

EXIT_OK, EXIT_VIOLATION, EXIT_ERROR = 0, 1, 2
MODEL_EXTENSIONS = (".step", ".stp", ".iges", ".igs", ".brep", ".brp")


def _items(entries, first, shapes, device):
    """Items for (name, motion) entries whose shapes are clearance.Shapes, instances
    of one shape (the same first) sharing one preparation."""
    options = PrepareOptions(device=device).as_core()
    return instance_items(entries, first, lambda f: shapes[f], lambda f, shape, twin: shape.prepare(options))


def _stored_objects(path):
    """(name, type) of every object a saved document holds (its Document.xml)."""
    try:
        with zipfile.ZipFile(path) as z:
            root = ET.fromstring(z.read("Document.xml"))
    except (OSError, KeyError, zipfile.BadZipFile, ET.ParseError) as exc:
        raise OSError(f"{path}: not a FreeCAD document ({exc})") from exc
    objects = root.find("Objects")
    return [(o.get("name"), o.get("type")) for o in (objects if objects is not None else [])
            if o.tag == "Object" and o.get("name")]


def _parts_from_fcstd(path, device, include_hidden=False, fasteners=(), on_open=None):
    """The document's parts (clearance.document.parts) as Items, instances of one
    shape sharing one preparation. Raises OSError naming every object that did
    not restore (its workbench missing), and InputError naming what the walk
    could not evaluate (a broken link): a part never goes missing without a word.
    on_open(doc, parts): what else is read from the document while it is open."""
    with open_document(path) as doc:
        found = parts(doc, include_hidden)
        if on_open is not None:
            on_open(doc, found)
        first = instances(found)
        shapes = {f: api.read(found[f].shape) for f in set(first)}
        out = _items([(p.name, placement_motion(p.placement)) for p in found], first, shapes, device)
        for item, part in zip(out, found):
            item.fastener = is_fastener(part, fasteners)
        return out


@contextlib.contextmanager
def open_document(path):
    """The saved document at path, open for the block. Raises OSError naming every
    object that did not restore (its workbench missing). A document already open
    (clearance-check run from FreeCAD's console) is read as it is and left open."""
    FreeCAD = freecad_on_path()  # /usr/bin/python3 too: what a document names restores
    preload_scripted_modules()
    stored = _stored_objects(path)  # also: a file that is no FreeCAD document fails here, clearly
    already = [d for d in FreeCAD.listDocuments().values() if os.path.realpath(d.FileName) == os.path.realpath(path)]
    doc = already[0] if already else FreeCAD.openDocument(path)
    try:
        missing = [] if already else [f"{name} ({kind})" for name, kind in stored if doc.getObject(name) is None]
        if missing:
            raise OSError(f"{path}: {len(missing)} objects could not be restored (is their workbench installed?): "
                          + ", ".join(missing))
        yield doc
    finally:
        if not already:
            FreeCAD.closeDocument(doc.Name)


def _model_files(paths):
    """The files named, a folder's model files in name order for a folder."""
    out = []
    for p in paths:
        if os.path.isdir(p):
            out += sorted(os.path.join(p, f) for f in os.listdir(p) if f.lower().endswith(MODEL_EXTENSIONS))
        elif os.path.isfile(p):
            out.append(p)
        else:
            raise FileNotFoundError(f"no such file: {p}")
    return out


def _parts(paths, device, include_hidden=False, fasteners=(), on_open=None):
    if len(paths) == 1 and paths[0].lower().endswith(".fcstd"):
        if not os.path.isfile(paths[0]):
            raise FileNotFoundError(f"no such file: {paths[0]}")
        return _parts_from_fcstd(paths[0], device, include_hidden, fasteners, on_open)
    files = _model_files(paths)
    entries, first, shapes = [], [], {}
    for f in files:
        # One part per solid, named by the file's product tree (STEP: 'as1/rod-assembly/nut[1]'), else 'SolidN';
        # instances of one product are one shape.
        base, start = os.path.basename(f), len(entries)
        named = api.read_named_parts(f)
        for p in named:
            if len(named) == 1:  # a file of one part is named by the file
                label = base
            else:
                label = p.name if len(files) == 1 else f"{base}/{p.name}"
            entries.append((label, p.placement))
            first.append(start + p.instance_of)
            shapes.setdefault(first[-1], p.shape)
    out = _items(entries, first, shapes, device)
    for item in out:
        item.fastener = matches(item.label, [p for p in fasteners if p != "auto"])
    return out


class Progress:
    """One line on stderr, rewritten in place: pairs done, failing so far, time left."""

    def __init__(self, enabled):
        self.enabled, self.t0, self.width = enabled, time.perf_counter(), 0

    def __call__(self, done, total, failed, k):
        if not self.enabled or total == 0:
            return
        elapsed = time.perf_counter() - self.t0
        left = f", about {elapsed / done * (total - done):.0f} s left" if done else ""
        line = f"clearance-check: {done}/{total} pairs measured, {failed} failing{left}"
        sys.stderr.write("\r" + line.ljust(self.width))
        self.width = len(line)
        if k is None:
            sys.stderr.write("\n")
        sys.stderr.flush()


def main(argv=None):
    args = _parser().parse_args(argv)
    if args.tolerance is None:  # a sweep's work grows as 1/tolerance where the distance holds steady
        args.tolerance = 1e-4 if args.sweep or args.joint else 1e-6
    if args.sweep and args.joint:
        print("clearance-check: error: --joint names the part it moves; leave out --sweep", file=sys.stderr)
        return EXIT_ERROR
    if args.sweep or args.joint:
        return _sweep(args)
    motion = next((f for f in ("rotate", "translate", "screw", "path") if getattr(args, f)), None)
    if motion:
        print(f"clearance-check: error: --{motion} moves the part that --sweep names; name one", file=sys.stderr)
        return EXIT_ERROR
    try:
        run = _check(args)
    except (OSError, ValueError, RuntimeError) as exc:
        print(f"clearance-check: error: {exc}", file=sys.stderr)
        return EXIT_ERROR
    table = _table(args, run)
    try:
        resolved = _compare(args.baseline, table.rows) if args.baseline else None
    except (OSError, ValueError) as exc:
        print(f"clearance-check: error: --baseline: {exc}", file=sys.stderr)
        return EXIT_ERROR
    new_failures = [r for r in table.failed if r.get("baseline") != "existing"]
    if args.json:
        _print_json(args, run, table, new_failures, resolved)
    else:
        _print_table(args, table, new_failures, resolved)
    try:
        _write_outputs(args, run.items, table.every_row)
    except OSError as exc:
        print(f"clearance-check: error: {exc}", file=sys.stderr)
        return EXIT_ERROR
    if table.errors:
        return EXIT_ERROR
    return EXIT_VIOLATION if new_failures else EXIT_OK


def _sweep(args):
    """clearance-check --sweep (cli_sweep): its exit code."""
    try:
        on_open = None
        if args.joint:  # the joint names the part and its motion, read as the document's parts are
            if len(args.files) != 1 or not args.files[0].lower().endswith(".fcstd"):
                raise ValueError("--joint names a joint of an Assembly: give one FCStd document")

            def on_open(doc, found):
                args.sweep, args.joint_motion = cli_sweep.joint_of(doc, found, args.joint, args.along)
        items = [p for p in _parts(args.files, args.device, args.include_hidden, args.fastener, on_open)
                 if not matches(p.label, args.exclude)]
        if len(items) < 2:
            raise api.InputError(f"{' '.join(args.files)}: needs at least two parts to sweep, found {len(items)}")
        return cli_sweep.run(args, items)
    except (OSError, ValueError, RuntimeError) as exc:
        print(f"clearance-check: error: {exc}", file=sys.stderr)
        return EXIT_ERROR


def _parser():
    """clearance-check's arguments."""
    ap = argparse.ArgumentParser(prog="clearance-check", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    _add_check_arguments(ap)
    _add_output_arguments(ap)
    cli_sweep.add_arguments(ap)
    return ap


def _add_check_arguments(ap):
    """What is checked, and how: the files, the tolerances, the pairs and parts."""
    ap.add_argument("files", nargs="+", metavar="FILE",
                    help="STEP/IGES/BREP files or folders of them, or one FCStd document")
    ap.add_argument("--tolerance", type=float, default=None, metavar="REL",
                    help="certified tolerance relative to the pair's size (default 1e-6; 1e-4 for --sweep)")
    ap.add_argument("--absolute-tolerance", type=float, default=None, metavar="ABS",
                    help="certified tolerance in model units (overrides --tolerance)")
    ap.add_argument("--min-clearance", type=float, default=0.0, metavar="X",
                    help="smallest acceptable distance; a pair whose certified lower bound is below fails "
                         "(unless its interval met the tolerance around X: at the limit)")
    ap.add_argument("--all-distances", action="store_true",
                    help="measure every pair to the tolerance, also those whose boxes decide it")
    ap.add_argument("--time-limit", type=float, default=None, metavar="S",
                    help="seconds one pair may refine; its certified interval stands as it is then")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, metavar="N",
                    help="measure N pairs at once (threads; default: one per core); the results are the same as "
                         "with one, in the same order")
    ap.add_argument("--scheduler", metavar="ADDRESS",
                    help="measure the pairs on a Dask distributed cluster (tcp://HOST:PORT of its dask-scheduler); "
                         "the answers are those of a local run")
    ap.add_argument("--exclude", action="append", default=[], metavar="NAME",
                    help="leave out the parts whose name matches (shell pattern on the label path, such as "
                         "'Assembly/Bolts[2]', or on its last label, such as 'nut*'; repeatable)")
    ap.add_argument("--include-hidden", action="store_true",
                    help="FCStd: check hidden objects too (hidden link sources and prototypes never)")
    ap.add_argument("--components", action="store_true",
                    help="treat sub-assemblies as components: only pairs between the top-level components")
    ap.add_argument("--fastener", action="append", default=[], metavar="NAME",
                    help="parts whose name matches are fasteners (pattern as --exclude; repeatable; 'auto': "
                         "the Fasteners workbench's objects and objects with a true Fastener property): their "
                         "pairs pass unless they interfere")


def _add_output_arguments(ap):
    """What is shown and written: the baseline, the table or JSON, JUnit, the report, progress."""
    ap.add_argument("--baseline", metavar="JSON",
                    help="an earlier run's --json output: each failing pair is marked new or existing, each pair "
                         "that failed then and passes now resolved; exit 1 only for new failures")
    ap.add_argument("--list-boxed", action="store_true",
                    help="list the pairs that passed on their boxes too (else they are counted)")
    ap.add_argument("--depth", action="store_true",
                    help="for interfering solids, also their certified depth: how far the first must move to come "
                         "free of the second, along the axis their boxes part soonest ('depth' in the JSON)")
    ap.add_argument("--overlap", action="store_true",
                    help="for interfering or nested solids, also their common volume (OCCT's Boolean common, fuzzy "
                         "by the tolerance, stopped after --time-limit or 30 s; 'overlap_volume', or "
                         "'overlap_problem' saying why not, in the JSON)")
    ap.add_argument("--json", action="store_true", help="print JSON instead of a table")
    ap.add_argument("--junit", metavar="FILE", help="also write JUnit XML: one testcase per pair, a failure for each "
                                                    "failing or interfering pair (for CI dashboards)")
    ap.add_argument("--report", metavar="DIR", help="also write DIR/index.html: the table of every pair and a picture "
                                                    "of each failing pair around its closest points")
    ap.add_argument("--device", default=None, help="compute device: cpu, opencl, opencl:N or part of a name")
    ap.add_argument("--progress", choices=("auto", "always", "never"), default="auto",
                    help="a progress line on stderr (auto: when stderr is a terminal)")


@dataclass
class Run:
    """A check done: its parts (Items), the index pairs measured and their
    (result, seconds, error), the pairs the boxes passed unlisted, and the
    seconds of each stage."""
    items: list
    pairs: list
    outcome: list
    boxed_unlisted: int
    times: dict


def _check(args):
    """Reads the parts, finds the pairs and measures them: a Run. Raises OSError,
    ValueError or RuntimeError (an error exit)."""
    started = time.perf_counter()
    items = [p for p in _parts(args.files, args.device, args.include_hidden, args.fastener)
             if not matches(p.label, args.exclude)]
    if len(items) < 2:
        raise api.InputError(f"{' '.join(args.files)}: needs at least two parts to check, found {len(items)}")
    times = {"read": time.perf_counter() - started}
    t0 = time.perf_counter()
    pairs, boxed_unlisted = _pairs(args, items)
    times["broadphase"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    outcome = _measure(args, items, pairs)
    times["pairs"] = time.perf_counter() - t0
    # One preparation per shape (instances share it), made inside the pairs' work when a first pair needs it.
    preparations = list({id(it.preparation): it.preparation for it in items}.values())
    times["prepare_cpu"] = sum(p.prepare_seconds for p in preparations)  # summed over threads
    return Run(items, pairs, outcome, boxed_unlisted, times)


def _pairs(args, items):
    """(pairs, boxed_unlisted): the index pairs to measure, and how many pairs the
    boxes passed without being listed (counted, not measured)."""
    n = len(items)
    every = args.all_distances or args.list_boxed or args.junit or args.report  # outputs that list every pair
    if every:
        pairs = [(i, j) for i in range(n) for j in range(i + 1, n)]
    else:  # the pairs the boxes leave, found without listing the others (10,000 parts: 50 million pairs)
        pairs = sorted(near_pairs([it.box for it in items], args.min_clearance))
    if args.components:
        of = component_names(items)
        pairs = [(i, j) for i, j in pairs if of[i] != of[j]]
    return pairs, (n * (n - 1) // 2 - len(pairs)) if not args.components else 0


def _measure(args, items, pairs):
    """[(result, seconds, error)] of the pairs: here (--jobs threads) or on --scheduler's cluster."""
    request = QueryOptions(tolerance=args.absolute_tolerance, relative_tolerance=args.tolerance,
                           time_limit=args.time_limit, depth=args.depth, overlap=args.overlap)
    show = args.progress == "always" or (args.progress == "auto" and sys.stderr.isatty())
    if args.jobs < 1:
        raise ValueError(f"--jobs must be at least 1, not {args.jobs}")
    if not args.scheduler:
        return check(items, pairs, args.min_clearance, request, args.all_distances, progress=Progress(show),
                     jobs=args.jobs)
    client = cluster.connect(args.scheduler)
    try:
        return cluster.check(client, items, pairs, [it.shape for it in items], args.min_clearance, request,
                             args.all_distances, progress=Progress(show), device=args.device)
    finally:
        client.close()


@dataclass
class Table:
    """A run's rows: every pair's (pair_row), the errors, the rows shown (measured
    pairs, and box-passed ones with --list-boxed; sorted), the box-passed pairs
    not shown, and the failing rows."""
    every_row: list
    errors: list
    rows: list
    boxed: int
    failed: list


def _table(args, run):
    """The Table of a Run: its rows at --min-clearance."""
    items = run.items
    every_row = [pair_row(items[i].label, items[j].label, r, args.min_clearance, seconds, error,
                          fastener=items[i].fastener or items[j].fastener)
                 for (i, j), (r, seconds, error) in zip(run.pairs, run.outcome)]
    errors = [{"a": r["label1"], "b": r["label2"], "error": r["error"]} for r in every_row if r["error"]]
    # The JSON's and the table's rows: measured pairs, and box-passed ones with --list-boxed.
    rows = [{"a": r["label1"], "b": r["label2"], "ok": r["passes"],
             **{k: v for k, v in r.items() if k not in ("label1", "label2", "passes", "error")}}
            for r in every_row if not r["error"] and (r["measured"] or args.list_boxed)]
    boxed = run.boxed_unlisted + sum(1 for r in every_row
                                     if not r["error"] and not r["measured"] and not args.list_boxed)
    rows.sort(key=lambda r: (not r["measured"], r["lower"]))
    return Table(every_row, errors, rows, boxed, [r for r in rows if not r["ok"]])


def _print_json(args, run, table, new_failures, resolved):
    """--json: the rows, the counts, the stage times and the preparations' memory."""
    prepared = [p for p in {id(it.preparation): it.preparation for it in run.items}.values() if p.memory_bytes]
    rows, failed = table.rows, table.failed
    print(json.dumps({"min_clearance": args.min_clearance, "pairs": rows, "failed": len(failed),
                      **({"new_failures": len(new_failures), "resolved": resolved} if args.baseline else {}),
                      "passed_on_boxes": table.boxed + sum(1 for r in rows if not r["measured"]),
                      "errors": table.errors, "stage_seconds": run.times, "prepared_shapes": len(prepared),
                      "prepared_mib_per_shape": (sum(p.memory_bytes for p in prepared) / len(prepared) / 2 ** 20
                                                if prepared else None)}, indent=2))


def _print_table(args, table, new_failures, resolved):
    """The table of the rows, their warnings and errors, the counts, the baseline's."""
    rows, errors, failed, boxed = table.rows, table.errors, table.failed, table.boxed
    w = max([44] + [len(r["a"]) + len(r["b"]) + 3 for r in rows])  # the pair column fits the longest names
    print(f"{'pair':<{w}} {'distance':>12} {'certified interval':>29} {'status':<12} {'elements':<18} {'s':>6}  result")
    for r in rows:
        print(_table_line(r, w))
    for r in rows:
        for warning in r["warnings"]:
            print(f"warning: {r['a']} - {r['b']}: {warning}")
    for e in errors:
        print(f"error: {e['a']} - {e['b']}: {e['error']}")
    boxes = boxed + sum(1 for r in rows if not r["measured"])
    print(f"{len(rows) + len(errors) + boxed} pairs ({boxes} passed on their boxes"
          + (", not listed: --list-boxed lists them" if boxed else "") + f"), {len(failed)} below the minimum "
          f"clearance {args.min_clearance:g} or interfering" + (f", {len(errors)} not measured" if errors else ""))
    if args.baseline:
        print(f"against {args.baseline}: {len(new_failures)} new failures, {len(failed) - len(new_failures)} "
              f"existing, {len(resolved)} resolved" + "".join(f"\nresolved: {a} - {b}" for a, b in resolved))


def _table_line(r, w):
    """One row of the table, its pair column w wide."""
    if not r["measured"]:
        return (f"{r['a'] + ' - ' + r['b']:<{w}} {distance_shown(r):>12} "
                f"{'[' + format(r['lower'], '.6g') + ', -]':>29} {r['status']:<12} {'boxes apart':<18} "
                f"{r['seconds']:6.2f}  ok")
    mark = f" [{r['baseline']}]" if "baseline" in r else ""
    interval = f"[{r['lower']:.6g}, {r['upper']:.6g}]"
    elements = f"{r['element1']}/{r['element2']}"
    note = "" if r["tolerance_reached"] else f" ({r['stop_reason']})"
    if r.get("depth"):
        note += f" ({depth_text(r['depth'])})"
    if r.get("overlap_volume") is not None:
        note += f" (overlap {r['overlap_volume']:.6g} mm3)"
    elif r.get("overlap_problem"):
        note += f" ({r['overlap_problem']})"
    verdict = "ok" if r["ok"] else "FAIL"
    if r["at_limit"]:
        verdict += " (at the limit)"
    if r["fastener"]:
        verdict += " (fastener)"
    # A decided pair's upper bound is not its distance: it shows ">= lower".
    return (f"{r['a'] + ' - ' + r['b']:<{w}} {distance_shown(r):>12} {interval:>29} {r['status']:<12} "
            f"{elements:<18} {r['seconds']:6.2f}  {verdict}{note}{mark}")


def _compare(path, rows):
    """Marks each failing row new or existing against an earlier --json run (its
    'baseline' key); returns the pairs that failed then and pass now."""
    with open(path) as f:
        earlier = json.load(f)
    if not isinstance(earlier, dict) or not isinstance(earlier.get("pairs"), list):
        raise ValueError(f"{path} is not clearance-check --json output")
    before = {frozenset((r["a"], r["b"])) for r in earlier["pairs"] if not r.get("ok", True)}
    now_failing = set()
    for r in rows:
        if not r["ok"]:
            key = frozenset((r["a"], r["b"]))
            now_failing.add(key)
            r["baseline"] = "existing" if key in before else "new"
    return sorted(tuple(sorted(k)) for k in before - now_failing)


def _write_outputs(args, items, rows):
    """--junit and --report: every pair, box-passed ones included."""
    if not args.junit and not args.report:
        return
    rows = sorted(rows, key=lambda r: (bool(r["error"]), not r["measured"], r["lower"] or 0.0))
    if args.junit:
        write_junit(args.junit, rows, args.min_clearance)
        print(f"JUnit XML: {args.junit}", file=sys.stderr)
    if args.report:
        by_label = {it.label: it for it in reversed(items)}
        meshes = {}

        def mesh(label):
            # A part's shape is in its own frame (instances share one): the picture shows
            # it where its motion puts it, with the global closest points.
            if label not in meshes:
                item = by_label[label]
                points, triangles = item.shape.tessellate(1e-3)
                m = placement_motion(item.motion)
                meshes[label] = ([(m[0] * x + m[1] * y + m[2] * z + m[9], m[3] * x + m[4] * y + m[5] * z + m[10],
                                   m[6] * x + m[7] * y + m[8] * z + m[11]) for x, y, z in points], triangles)
            return meshes[label]

        def overlap(row):  # the interfering parts' common solid, for the picture
            a, b = by_label[row["label1"]], by_label[row["label2"]]
            fuzzy = max(row["tolerance"] or 0.0, 1e-7)
            points, triangles, volume, _ = api.common_piece(a.shape, placement_motion(a.motion), b.shape,
                                                            placement_motion(b.motion), fuzzy, args.time_limit or 30.0)
            return (points, triangles, volume) if triangles else None

        page = write_report(args.report, rows, args.min_clearance, mesh, box=lambda label: by_label[label].box,
                            title="clearance-check " + " ".join(os.path.basename(f) for f in args.files),
                            overlap=overlap)
        print(f"report: {page}", file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main())
