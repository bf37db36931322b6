"""clearance-check --sweep: one part moved through a motion against every other
part, each pair's minimum over the whole range certified (clearance.sweep).

    clearance-check FILE --sweep PART --rotate X,Y,Z:DX,DY,DZ:START:END    (degrees)
    clearance-check FILE --sweep PART --translate DX,DY,DZ:START:END       (mm)
    clearance-check FILE --sweep PART --screw X,Y,Z:DX,DY,DZ:START:END:PITCH
    clearance-check FILE --sweep PART --path KEYFRAMES.json
    clearance-check ASSEMBLY.FCStd --joint JOINT [--along rotation|translation]   (FreeCAD 1.0)

The motion is applied on top of the part's own placement. KEYFRAMES.json is a list
of placements, each {"base": [x, y, z], "axis": [x, y, z], "angle": degrees} or the
12 numbers of x' = R x + t (R row-major, then t). A pair fails when its minimum over
the range falls below --min-clearance (or the parts touch or interfere); for each,
the first parameter where it does is bracketed to --parameter-tolerance. --joint
takes an Assembly joint's moving part through the joint's range (its limits, or a
full turn), the parameter being the joint's own angle or length (clearance.joint_motion).
"""

import json
import math
import sys
import time

from . import api
from .document import matches
from .enums import Status
from .motion import Motion
from .sweep import sweep
from .verdict import passes


def add_arguments(ap):
    g = ap.add_argument_group("sweep (the minimum over a motion)")
    g.add_argument("--sweep", metavar="PART", help="the part to move (a name or glob, as the table names parts)")
    kind = g.add_mutually_exclusive_group()
    kind.add_argument("--rotate", metavar="X,Y,Z:DX,DY,DZ:START:END",
                      help="about the line through X,Y,Z along DX,DY,DZ, from START to END degrees")
    kind.add_argument("--translate", metavar="DX,DY,DZ:START:END", help="along DX,DY,DZ, from START to END mm")
    kind.add_argument("--screw", metavar="X,Y,Z:DX,DY,DZ:START:END:PITCH",
                      help="a rotation advancing PITCH mm along its axis a turn")
    kind.add_argument("--path", metavar="FILE.json", help="keyframe placements (a JSON list), t from 0 to n-1")
    kind.add_argument("--joint", metavar="JOINT",
                      help="an Assembly joint of the FCStd (FreeCAD 1.0; revolute, slider, cylindrical): its moving "
                           "part through the joint's range, in the joint's angle (degrees) or length (mm)")
    g.add_argument("--along", choices=("rotation", "translation"), default=None,
                   help="--joint on a cylindrical joint: turn (default) or slide")
    g.add_argument("--parameter-tolerance", type=float, default=None, metavar="DT",
                   help="how closely the first parameter below the minimum clearance is bracketed "
                        "(default 1e-4 of the range)")


def _numbers(text, n, what):
    try:
        out = [float(x) for x in text.split(",")]
    except ValueError:
        out = []
    if len(out) != n or not all(math.isfinite(x) for x in out):
        raise ValueError(f"{what}: expected {n} numbers separated by commas, got '{text}'")
    return out


def joint_of(doc, found, label, along=None):
    """(the moving part's name, as the table names parts; the joint's Motion) of the
    joint labelled `label` in the open document doc, whose parts are `found`;
    ValueError where there is none."""
    from .assembly import is_joint, joint_motion
    joints = [o for o in doc.Objects if is_joint(o) and getattr(o, "JointType", None)]
    chosen = [j for j in joints if matches(j.Label, [label]) or j.Name == label]
    if len(chosen) != 1:
        names = ", ".join(j.Label for j in joints) or "none"
        raise ValueError(f"--joint '{label}' names {len(chosen)} joints, not one; the joints are: {names}")
    jm = joint_motion(chosen[0], along)
    moving = [p.name for p in found if any(o is jm.moving for o in p.chain)]
    if len(moving) != 1:
        raise ValueError(f"--joint '{label}': its moving part {jm.moving.Label} is {len(moving)} parts, not one")
    return moving[0], jm.motion


def motion_of(args):
    """The clearance.Motion the arguments name; ValueError for a malformed one."""
    if getattr(args, "joint_motion", None) is not None:
        return args.joint_motion
    if args.rotate or args.screw:
        text = args.rotate or args.screw
        fields = text.split(":")
        if len(fields) != (4 if args.rotate else 5):
            raise ValueError(f"--{'rotate' if args.rotate else 'screw'}: expected "
                             f"X,Y,Z:DX,DY,DZ:START:END{'' if args.rotate else ':PITCH'}, got '{text}'")
        center, axis = _numbers(fields[0], 3, "the centre"), _numbers(fields[1], 3, "the axis")
        start, end = _numbers(fields[2], 1, "START")[0], _numbers(fields[3], 1, "END")[0]
        if args.rotate:
            return Motion.rotation(center, axis, start, end)
        return Motion.screw(center, axis, start, end, _numbers(fields[4], 1, "PITCH")[0])
    if args.translate:
        fields = args.translate.split(":")
        if len(fields) != 3:
            raise ValueError(f"--translate: expected DX,DY,DZ:START:END, got '{args.translate}'")
        return Motion.translation(_numbers(fields[0], 3, "the direction"), _numbers(fields[1], 1, "START")[0],
                                  _numbers(fields[2], 1, "END")[0])
    if args.path:
        with open(args.path, encoding="utf-8") as f:
            frames = json.load(f)
        if not isinstance(frames, list):
            raise ValueError(f"{args.path}: expected a JSON list of placements")
        return Motion.path([_placement(p, k, args.path) for k, p in enumerate(frames)])
    raise ValueError("--sweep needs a motion: --rotate, --translate, --screw, --path or --joint")


def _placement(p, k, path):
    if isinstance(p, list) and len(p) == 12:
        return [float(x) for x in p]
    if isinstance(p, dict):
        base, axis, angle = p.get("base", [0, 0, 0]), p.get("axis", [0, 0, 1]), float(p.get("angle", 0))
        c, s = math.cos(math.radians(angle)), math.sin(math.radians(angle))
        n = math.sqrt(sum(float(a) ** 2 for a in axis))
        if len(base) != 3 or len(axis) != 3 or not n > 0:
            raise ValueError(f"{path}: placement {k}: base and axis must be 3 numbers, the axis not zero")
        x, y, z = (float(a) / n for a in axis)
        t = 1 - c
        r = [c + x * x * t, x * y * t - z * s, x * z * t + y * s, y * x * t + z * s, c + y * y * t, y * z * t - x * s,
             z * x * t - y * s, z * y * t + x * s, c + z * z * t]
        return r + [float(b) for b in base]
    raise ValueError(f"{path}: placement {k}: expected {{'base', 'axis', 'angle'}} or 12 numbers")


def run(args, items):
    """Sweeps args.sweep against every other item; prints the table (or JSON); the exit
    code: 0 every pair passes, 1 one fails, 2 an error."""
    motion = motion_of(args)
    moving = [it for it in items if matches(it.label, [args.sweep])]
    if len(moving) != 1:
        names = ", ".join(it.label for it in items[:12]) + (", ..." if len(items) > 12 else "")
        raise ValueError(f"--sweep '{args.sweep}' names {len(moving)} parts, not one; the parts are: {names}")
    moving = moving[0]
    body = moving.body()
    if body is None:
        raise RuntimeError(f"{moving.label}: {moving.error}")
    others = [it for it in items if it is not moving]
    show = args.progress == "always" or (args.progress == "auto" and sys.stderr.isatty())
    rows, t0 = [], time.perf_counter()
    for k, it in enumerate(others):
        if show:
            sys.stderr.write(f"\rclearance-check: sweeping {moving.label} past {k + 1}/{len(others)} parts"
                             f" ({time.perf_counter() - t0:.0f} s)")
            sys.stderr.flush()
        rows.append(_pair(args, motion, moving, body, it))
    if show:
        sys.stderr.write("\n")
    failed = [r for r in rows if r["error"] or not r["passes"]]
    if args.json:
        json.dump({"moving": moving.label, "motion": repr(motion), "minimum_clearance": args.min_clearance,
                   "pairs": rows, "failed": len(failed), "seconds": time.perf_counter() - t0}, sys.stdout, indent=1)
        print()
    else:
        _print(moving, motion, rows, args.min_clearance)
    if any(r["error"] for r in rows):
        return 2
    return 1 if failed else 0


def _pair(args, motion, moving, body, other):
    row = {"moving": moving.label, "fixed": other.label, "error": None, "passes": False}
    fixed = other.preparation.second().body() if other.preparation is moving.preparation else other.body()
    if fixed is None:
        row["error"] = other.error
        return row
    try:
        s = sweep(body, fixed, motion, minimum_clearance=args.min_clearance, tolerance=args.absolute_tolerance,
                  relative_tolerance=args.tolerance,
                  parameter_tolerance=args.parameter_tolerance, time_limit=args.time_limit,
                  placement1=moving.motion, placement2=other.motion, decide=not args.all_distances)
    except (ValueError, RuntimeError, api.InputError) as exc:
        row["error"] = str(exc)
        return row
    row.update(s.as_dict())
    row["passes"] = s.status not in (Status.contact, Status.interference, Status.undetermined) and passes(
        s.status, s.lower, args.min_clearance, s.upper, s.tolerance)
    return row


def _print(moving, motion, rows, minimum):
    print(f"{moving.label} moved by {motion}: minimum over the range against each part (min clearance {minimum:g})")
    w = max([len(r["fixed"]) for r in rows] + [4])
    print(f"{'part':<{w}}  {'status':<12} {'lower':>12} {'upper':>12} {'at':>10}  {'first below':<24} queries")
    # A pair decided above the minimum clearance all along shows its lower bound only
    # (">= lower", as the check's table does); --all-distances measures each to the tolerance.
    for r in sorted(rows, key=lambda r: (r["error"] is None, r.get("lower", 0))):
        if r["error"]:
            print(f"{r['fixed']:<{w}}  error: {r['error']}")
            continue
        first = f"[{r['first_below'][0]:.6g}, {r['first_below'][1]:.6g}]" if r["first_below"] else "never"
        mark = "" if r["passes"] else "  FAILS"
        decided = r["stop_reason"] == "decided"
        lower = f">= {r['lower']:.6g}" if decided else f"{r['lower']:.6g}"
        upper, at = ("-", "-") if decided else (f"{r['upper']:.6g}", f"{r['at']:.5g}")
        print(f"{r['fixed']:<{w}}  {r['status']:<12} {lower:>12} {upper:>12} {at:>10}  {first:<24} {r['queries']}{mark}")
