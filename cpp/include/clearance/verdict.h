// A pair's class and whether it meets a minimum clearance: the words every caller
// (the CLI, the workbench, the reports) shares, decided here once.
#pragma once

namespace clearance {

// The class of a pair, from its certified distance and the shapes' solids
// (docs/ARCHITECTURE.md, "Classification"): clear; contact (touching within the
// tolerance, nothing inside the other); interference (volumes overlap, or a shell or
// wire passes into a solid); containment (one side inside a solid of the other
// without surface contact; a point inside a solid too); undetermined (a query that
// stopped early with lower <= tolerance < upper, nothing inside the other).
enum class ContactStatus { clear, contact, interference, containment, undetermined };

// "clear", "contact", "interference", "containment", "undetermined": the words of the
// JSON and of the Python API's str().
const char* describe(ContactStatus status);

// Whether a pair meets a minimum clearance X, the one rule for every caller: never
// for interference or containment; a fastener's pair (it is meant to touch) whenever
// it does not interfere; contact otherwise only when X <= 0 (lower >= X); a clear or
// undetermined pair when its certified lower bound reaches X, or when it is at the
// limit (at_limit).
bool meets_minimum(ContactStatus status, double lower, double upper, double minimum_clearance, double tolerance,
                   bool fastener = false);
// A fit at its specification: the certified interval met the tolerance and holds X
// (lower < X <= upper), so the distance is X to within what was asked for. Such a
// pair passes: failing it would fail it on the last micrometre of the tolerance. A
// pair only decided (its interval wider than the tolerance) is never at the limit.
bool at_limit(double lower, double upper, double minimum_clearance, double tolerance);

}  // namespace clearance
