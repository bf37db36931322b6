"""What an analysis or a check writes out: the results as CSV or JSON, the HTML
report with a picture of each failing pair (clearance.html_report), and JUnit
XML for CI dashboards (clearance-check --junit)."""

import csv
import json
import xml.etree.ElementTree as ET

from .enums import Status
from .html_report import write_report


CSV_COLUMNS = ["label1", "label2", "distance", "lower", "upper", "status", "passes", "minimum_clearance",
               "element1", "element2", "tolerance_reached", "stop_reason", "seconds", "object1", "object2"]


def export_csv(results, path):
    """Writes the results table as CSV (one row per pair, CSV_COLUMNS)."""
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_COLUMNS, extrasaction="ignore")
        w.writeheader()
        for p in results:
            w.writerow(p.as_dict())


def export_json(results, path):
    """Writes {"pairs": [...], "failed": N} as JSON."""
    rows = [p.as_dict() for p in results]
    with open(path, "w") as f:
        json.dump({"pairs": rows, "failed": sum(1 for r in rows if not r["passes"])}, f, indent=2)


def export_report(results, folder, title="Clearance analysis"):
    """Writes folder/index.html: the table of every pair and a picture of each
    failing pair around its closest points (clearance.html_report). Returns the page."""
    objects = {o.name: o for p in results for o in (p.object1, p.object2)}
    shapes = {}

    def shape(label):  # in the document's frame, as the results' points are
        if label not in shapes:
            shapes[label] = objects[label].global_shape()
        return shapes[label]

    def tessellated(s):
        points, triangles = s.tessellate(max(1e-3 * s.BoundBox.DiagonalLength, 1e-9))
        return [(v.x, v.y, v.z) for v in points], triangles

    def mesh(label):
        return tessellated(shape(label))

    def box(label):
        b = shape(label).BoundBox
        return (b.XMin, b.YMin, b.ZMin, b.XMax, b.YMax, b.ZMax)

    def overlap(row):  # the interfering parts' common solid, for the picture
        from .make.overlap import common_solid
        try:
            common = common_solid(shape(row["label1"]), shape(row["label2"]), max(row["tolerance"] or 0.0, 1e-7))
        except RuntimeError:  # OCCT's Boolean failed: the picture goes without it
            return None
        return (*tessellated(common), common.Volume)

    minimum = results[0].minimum_clearance if results else 0.0
    return write_report(folder, [p.as_dict() for p in results], minimum, mesh, box, title=title, overlap=overlap)


# JUnit XML of a clearance check: one testcase per pair, a <failure> for each pair
# below the minimum clearance or interfering (the certified interval in its
# message), an <error> for each pair that could not be measured. Rows are as
# clearance.pairs.pair_row gives them.
def _interval(r):
    if not r["measured"]:
        return f"[{r['lower']:.9g}, -] (boxes apart)"
    return f"[{r['lower']:.9g}, {r['upper']:.9g}]"


def write_junit(path, rows, minimum_clearance, suite="clearance-check"):
    """Writes the JUnit XML file at path."""
    failures = [r for r in rows if not r.get("error") and not r["passes"]]
    errors = [r for r in rows if r.get("error")]
    total = sum(r.get("seconds") or 0.0 for r in rows)
    suites = ET.Element("testsuites", name=suite, tests=str(len(rows)), failures=str(len(failures)),
                        errors=str(len(errors)), time=f"{total:.3f}")
    ts = ET.SubElement(suites, "testsuite", name=suite, tests=str(len(rows)), failures=str(len(failures)),
                       errors=str(len(errors)), skipped="0", time=f"{total:.3f}")
    props = ET.SubElement(ts, "properties")
    ET.SubElement(props, "property", name="minimum_clearance", value=f"{minimum_clearance:g}")
    for r in rows:
        case = ET.SubElement(ts, "testcase", classname=suite, name=f"{r['label1']} - {r['label2']}",
                             time=f"{r.get('seconds') or 0.0:.3f}")
        if r.get("error"):
            ET.SubElement(case, "error", type="not measured", message=r["error"]).text = r["error"]
            continue
        detail = (f"status {r['status']}, certified interval {_interval(r)}, minimum clearance {minimum_clearance:g}"
                  + (f", closest elements {r['element1']}/{r['element2']}" if r.get("element1") else ""))
        if not r["passes"]:
            kind = "below minimum clearance" if r["status"] == Status.clear else str(r["status"])
            ET.SubElement(case, "failure", type=kind, message=f"{kind}: {detail}").text = (
                detail + (f"\npoints {r['point1']} and {r['point2']}" if r.get("point1") else ""))
        else:
            ET.SubElement(case, "system-out").text = detail + (" (at the limit)" if r.get("at_limit") else "")
    ET.ElementTree(suites).write(path, encoding="utf-8", xml_declaration=True)
