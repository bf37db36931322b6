/* grid_points: evaluates every grid point of every face of a body in one
 * launch (paper sec. 2.2). One work-item per grid point: the point in double
 * (it feeds refits and upper bounds) and the unit normal in float (display).
 * Inputs: the body's FaceTable array, grid_first (first grid point per face),
 * knots, homogeneous poles and grid parameters (lines). */
__kernel void grid_points(__global const FaceTable* faces, int nfaces, __global const int* grid_first,
                          __global const double* knots, __global const double* poles,
                          __global const double* lines, __global double* points, __global float* normals,
                          int npoints) {
  int g = get_global_id(0);
  if (g >= npoints) return;
  grid_point_at(faces, nfaces, grid_first, knots, poles, lines, points, normals, g);
}
