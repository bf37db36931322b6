/* voxel_ranges: for each leaf box, the range of voxels of the body's voxel
 * grid (paper sec. 5.4, 40^3 by default) it overlaps, as 6 ints
 * (x0, y0, z0, x1, y1, z1, inclusive); empty boxes get x0 > x1. The host turns
 * the ranges into per-voxel face lists. */
__kernel void voxel_ranges(__global const Box* boxes, __global const int* index, VoxelGrid grid,
                           __global int* out, int n) {
  int i = get_global_id(0);
  if (i >= n) return;
  voxel_range_of(boxes[index[i]], grid, out + 6 * i);
}
