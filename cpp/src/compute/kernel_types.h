// The kernels' plain types and element functions (cpp/kernels/shared/), seen
// from C++: the CPU backend runs the very functions the OpenCL kernels run.
#pragma once

#include <math.h>

#include <cmath>
#include <cstdint>

namespace clearance::compute {
#include "shared/prelude.h"
#include "shared/nurbs_eval.h"
#include "shared/box_distance.h"
#include "shared/cell_bounds.h"
#include "shared/even_odd.h"
#include "shared/trim_classify.h"
#include "shared/hierarchy.h"
#include "shared/voxels.h"
#include "shared/patch_bound.h"
}  // namespace clearance::compute
