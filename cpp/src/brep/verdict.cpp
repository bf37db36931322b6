#include "clearance/verdict.h"

namespace clearance {

const char* describe(ContactStatus status) {
  switch (status) {
    case ContactStatus::clear: return "clear";
    case ContactStatus::contact: return "contact";
    case ContactStatus::interference: return "interference";
    case ContactStatus::containment: return "containment";
    case ContactStatus::undetermined: return "undetermined";
  }
  return "";
}

bool meets_minimum(ContactStatus status, double lower, double upper, double minimum_clearance, double tolerance,
                   bool fastener) {
  if (status == ContactStatus::interference || status == ContactStatus::containment) return false;
  if (fastener && (status == ContactStatus::clear || status == ContactStatus::contact)) return true;
  if (lower >= minimum_clearance) return true;
  // Decided at X to within the tolerance (the query stops at lower >= X - tolerance,
  // DistanceRequest::minimum_clearance), or at the limit, which implies it.
  return status == ContactStatus::clear && lower >= minimum_clearance - tolerance && upper >= minimum_clearance;
}

bool at_limit(double lower, double upper, double minimum_clearance, double tolerance) {
  // The width with a rounding's slack (a decision stops at lower = X - tolerance,
  // computed in floating point); the lower bound without: at the limit is always a
  // pass (meets_minimum).
  return minimum_clearance - tolerance <= lower && lower < minimum_clearance && minimum_clearance <= upper &&
         upper - lower <= tolerance * (1 + 1e-9);
}

}  // namespace clearance
