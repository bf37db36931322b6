// The even-odd rule's step on Vec2s: the kernels' ray_crosses (kernels/shared/even_odd.h),
// so the C++ inside tests and the cell classification count the same crossings.
#pragma once

#include "clearance/vec.h"
#include "compute/kernel_types.h"

namespace clearance {

// Does the ray from p towards +s cross segment a-b (half-open in t)? a first: the
// crossing's s is taken from it.
inline bool crosses_ray(Vec2 a, Vec2 b, Vec2 p) { return compute::ray_crosses(a.x, a.y, b.x, b.y, p.x, p.y); }

}  // namespace clearance
