"""A clearance report a reviewer can look at: one HTML page (index.html) with the
table of every pair and, for each failing pair, a picture of both parts around
their closest points (pair_picture). Written by `clearance-check --report DIR`
and by the analysis panel. Rows are as report_rows() gives them; meshes(label)
returns a part's (points, triangles) and box(label) its box, or None."""

import html
import os

from . import pair_picture
from .enums import Status
from .pairs import distance_shown

STYLE = """body{font-family:sans-serif;margin:1.5em;color:#222}
table{border-collapse:collapse;font-size:13px}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}
th{background:#eee}td.n{text-align:right;font-family:monospace}tr.fail{background:#fde4e1}
tr.error{background:#eee}figure{margin:1.5em 0}figcaption{font-size:13px}img{max-width:100%;border:1px solid #ccc}"""


def _fmt(x):
    return "-" if x is None else f"{x:.9g}"


def _point(p):
    return "(" + ", ".join(f"{x:.6g}" for x in p) + ")"


def _verdict(r):
    if r.get("error"):
        return "not measured"
    if not r["passes"]:
        return "FAIL"
    return "ok (at the limit)" if r.get("at_limit") else "ok"


def write_report(folder, rows, minimum_clearance, meshes, box=lambda label: None, title="Clearance report",
                 progress=None, overlap=lambda row: None):
    """Writes folder/index.html and one PNG per failing pair with closest
    points; returns the page's path. overlap(row): for an interfering pair, the
    (points, triangles, volume) of the parts' common solid, drawn in its picture,
    or None."""
    os.makedirs(folder, exist_ok=True)
    failing = [r for r in rows if not r.get("error") and not r["passes"]]
    pictures = {}
    for n, r in enumerate(failing):
        if progress:
            progress(n, len(failing))
        if not r.get("point1") or not r.get("point2"):
            continue
        name = f"pair-{n + 1}.png"
        verdict = str(r["status"]) if r["status"] != Status.clear else "below the minimum"
        common = overlap(r) if r["status"] == Status.interference else None
        pair_picture.render(os.path.join(folder, name), meshes(r["label1"]), meshes(r["label2"]),
                            r["point1"], r["point2"],
                            f"{r['label1']} - {r['label2']}: {verdict}, certified [{_fmt(r['lower'])}, "
                            f"{_fmt(r['upper'])}], minimum {minimum_clearance:g}",
                            labels=(r["label1"], r["label2"]), boxes=(box(r["label1"]), box(r["label2"])),
                            mark=None if r["status"] == Status.clear else str(r["status"]),
                            overlap=common[:2] if common else None,
                            overlap_label=f"overlap, {common[2]:.6g} mm3" if common else "")
        pictures[id(r)] = name
    e = html.escape
    out = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{e(title)}</title><style>{STYLE}</style></head><body>",
           f"<h1>{e(title)}</h1>",
           f"<p>{len(rows)} pairs, minimum clearance {minimum_clearance:g}: <b>{len(failing)} failing</b>"
           f"{', ' + str(sum(1 for r in rows if r.get('error'))) + ' not measured' if any(r.get('error') for r in rows) else ''}."
           " Intervals are certified: the distance lies in [lower, upper]. A pair passed on its parts' boxes has"
           " the boxes' gap as its lower bound and was not measured further.</p>"]
    for r in failing:
        if id(r) in pictures:
            out.append(f"<figure><img src='{pictures[id(r)]}' alt='{e(r['label1'])} and {e(r['label2'])}'>"
                       f"<figcaption>{e(r['label1'])} ({e(str(r.get('element1')))}) - {e(r['label2'])} "
                       f"({e(str(r.get('element2')))}): {e(r['status'])}, closest points {_point(r['point1'])} and "
                       f"{_point(r['point2'])}</figcaption></figure>")
    out.append("<table><tr><th>pair</th><th>status</th><th>distance</th><th>lower</th><th>upper</th><th>elements</th>"
               "<th>seconds</th><th>result</th><th>note</th></tr>")
    for r in rows:
        cls = "error" if r.get("error") else "" if r["passes"] else "fail"
        note = r.get("error") or ("boxes apart" if not r["measured"] else
                                  "" if r.get("tolerance_reached") else r.get("stop_reason", ""))
        elements = f"{r['element1']}/{r['element2']}" if r.get("element1") else ""
        shown = "" if r.get("error") else distance_shown(r)  # a pair only decided: ">= lower", never its upper bound
        out.append(f"<tr class='{cls}'><td>{e(r['label1'])} - {e(r['label2'])}</td><td>{e(r.get('status') or '')}</td>"
                   f"<td class='n'>{e(shown)}</td><td class='n'>{_fmt(r.get('lower'))}</td><td class='n'>{_fmt(r.get('upper'))}</td>"
                   f"<td>{e(elements)}</td><td class='n'>{(r.get('seconds') or 0.0):.2f}</td>"
                   f"<td>{_verdict(r)}</td><td>{e(note or '')}</td></tr>")
    out.append("</table></body></html>")
    path = os.path.join(folder, "index.html")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(out))
    return path
