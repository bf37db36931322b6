/* Per-cell kernels, one work-item per cell of the whole body:
 *  classify_cells: inside / outside / boundary against the trim loops (sec. 5.3);
 *  leaf_cells:     surface deviation K (eq. 1-4) and the leaf box, the corner box
 *                  expanded by K_axis; culled (outside) cells get the empty box;
 *  refit_cells:    after a rigid motion, the box of the moved grid points
 *                  expanded by K_dist (rotation invariant), from the stored points;
 *                  a boundary cell's, of its pieces inside the trims (CellPieces). */
__kernel void classify_cells(__global const FaceTable* faces, int nfaces, __global const int* cell_first,
                             __global const double* lines, __global const double* segs,
                             __global uchar* classes, int ncells) {
  int c = get_global_id(0);
  if (c >= ncells) return;
  classes[c] = (uchar)classify_cell_at(faces, nfaces, cell_first, lines, segs, c);
}

__kernel void leaf_cells(__global const FaceTable* faces, int nfaces, __global const int* cell_first,
                         __global const double* lines, __global const float* span_bounds,
                         __global const double* points, __global const uchar* classes,
                         __global float* k, __global Box* nodes, int ncells) {
  int c = get_global_id(0);
  if (c >= ncells) return;
  leaf_cell_at(faces, nfaces, cell_first, lines, span_bounds, points, classes, k, nodes, c);
}

__kernel void refit_cells(__global const FaceTable* faces, int nfaces, __global const int* cell_first,
                          __global const double* points, __global const uchar* classes,
                          __global const float* k, __global const int* piece_first,
                          __global const double* piece_points, __global const float* piece_grow, int has_pieces,
                          __global const double* motion, __global Box* nodes, int ncells) {
  int c = get_global_id(0);
  if (c >= ncells) return;
  refit_cell_at(faces, nfaces, cell_first, points, classes, k, piece_first, piece_points, piece_grow, has_pieces,
                motion, nodes, c);
}
