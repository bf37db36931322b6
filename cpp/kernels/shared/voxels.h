/* Voxel grid of a body (paper sec. 5.4): dims[k] voxels of edge size[k] from origin. */
#ifndef CLEARANCE_VOXELS_H
#define CLEARANCE_VOXELS_H
#include "prelude.h"

typedef struct {
  float origin[3];
  float size[3];
  int dims[3];
  int pad;
} VoxelGrid;

/* A slack of 1e-4 voxel on both sides: a point on a voxel face may be counted in
 * either neighbour by whoever rounds, so both neighbours list the face. */
#define VOXEL_SLACK 1.0e-4f

FN void voxel_range_of(Box b, VoxelGrid grid, GLOBAL int* out) {
  if (box_is_empty(b)) {
    for (int k = 0; k < 3; ++k) { out[k] = 1; out[3 + k] = 0; }
    return;
  }
  for (int k = 0; k < 3; ++k) {
    float a = floor((b.lo[k] - grid.origin[k]) / grid.size[k] - VOXEL_SLACK);
    float c = floor((b.hi[k] - grid.origin[k]) / grid.size[k] + VOXEL_SLACK);
    out[k] = (int)fmin(fmax(a, 0.0f), (float)(grid.dims[k] - 1));
    out[3 + k] = (int)fmin(fmax(c, 0.0f), (float)(grid.dims[k] - 1));
  }
}

#endif
