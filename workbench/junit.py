"""JUnit XML of a clearance check, for CI dashboards: one testcase per pair, a
<failure> for each pair below the minimum clearance or interfering (the
certified interval in its message), an <error> for each pair that could not be
measured. Rows are as report_rows() gives them."""

import xml.etree.ElementTree as ET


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
            kind = "below minimum clearance" if r["status"] == "clear" else r["status"]
            ET.SubElement(case, "failure", type=kind, message=f"{kind}: {detail}").text = (
                detail + (f"\npoints {r['point1']} and {r['point2']}" if r.get("point1") else ""))
        else:
            ET.SubElement(case, "system-out").text = detail + (" (at the limit)" if r.get("at_limit") else "")
    ET.ElementTree(suites).write(path, encoding="utf-8", xml_declaration=True)
