/* Distance primitives over candidate lists (paper sec. 3.1-3.2, 5.1-5.2):
 *  box_pairs_minmax:   min/max distance of box pairs (eq. 13-20);
 *  point_boxes_minmax: min/max distance from a point to listed boxes (eq. 5-12);
 *  expand_pairs:       each pair to its 4x4 children pairs (a leaf stands for itself),
 *                      16 slots per input pair, -1 where a slot is unused;
 *  min_reduce:         per work-group minimum of the mins and of the maxes;
 *  compact_below:      stream compaction of the pairs whose min is <= cutoff;
 *  patch_pair_bounds:  the refinement's certified lower bound of patch pairs (sec. 5.3). */
__kernel void box_pairs_minmax(__global const Box* a, __global const Box* b, __global const int* pairs,
                               __global MinMax* out, int n) {
  int i = get_global_id(0);
  if (i >= n) return;
  out[i] = box_box_minmax(a[pairs[2 * i]], b[pairs[2 * i + 1]]);
}

__kernel void point_boxes_minmax(Box point, __global const Box* boxes, __global const int* index,
                                 __global MinMax* out, int n) {
  int i = get_global_id(0);
  if (i >= n) return;
  out[i] = point_box_minmax(point, boxes[index[i]]);
}

__kernel void expand_pairs(__global const int* children_a, __global const int* children_b,
                           __global const int* pairs, __global int* out, int n) {
  int i = get_global_id(0);
  if (i >= n) return;
  expand_pair_at(children_a, children_b, pairs, out, i);
}

__kernel void min_reduce(__global const MinMax* in, int n, __global MinMax* partial, __local MinMax* scratch) {
  int lid = get_local_id(0), size = get_local_size(0);
  MinMax m;
  m.min = INFINITY;
  m.max = INFINITY;
  for (int i = get_global_id(0); i < n; i += get_global_size(0)) {
    m.min = fmin(m.min, in[i].min);
    m.max = fmin(m.max, in[i].max);
  }
  scratch[lid] = m;
  barrier(CLK_LOCAL_MEM_FENCE);
  for (int s = size / 2; s > 0; s /= 2) {
    if (lid < s) {
      scratch[lid].min = fmin(scratch[lid].min, scratch[lid + s].min);
      scratch[lid].max = fmin(scratch[lid].max, scratch[lid + s].max);
    }
    barrier(CLK_LOCAL_MEM_FENCE);
  }
  if (lid == 0) partial[get_group_id(0)] = scratch[0];
}

__kernel void compact_below(__global const MinMax* mm, __global const int* pairs, float cutoff,
                            __global int* out, volatile __global int* count, int n) {
  int i = get_global_id(0);
  if (i >= n || !(mm[i].min <= cutoff)) return;
  int slot = atomic_inc(count);
  out[2 * slot] = pairs[2 * i];
  out[2 * slot + 1] = pairs[2 * i + 1];
}

__kernel void patch_pair_bounds(__global const PatchRecord* ra, __global const int* ends_a,
                                __global const double* points_a, __global const SurfaceRecord* surfaces_a,
                                __global const PatchRecord* rb, __global const int* ends_b,
                                __global const double* points_b, __global const SurfaceRecord* surfaces_b,
                                __global const int* pairs, __global const double* floors, PatchPairArgs args,
                                __global double* out, int n) {
  int i = get_global_id(0);
  if (i >= n) return;
  patch_pair_bound_at(ra, ends_a, points_a, surfaces_a, rb, ends_b, points_b, surfaces_b, pairs, floors, &args, out, i);
}
