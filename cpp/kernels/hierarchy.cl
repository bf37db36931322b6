/* build_parents: one level of the 4-ary AABB hierarchy of every face (paper
 * Fig. 10, mip-map layout): each parent is the union of its up to 2x2
 * children; empty (culled) children drop out of the union by themselves.
 * One work-item per parent node at this level, across all faces that have it. */
__kernel void build_parents(__global const LevelLink* links, int nlinks, __global const int* parent_first,
                            __global Box* nodes, int nparents) {
  int g = get_global_id(0);
  if (g >= nparents) return;
  build_parent_at(links, nlinks, parent_first, nodes, g);
}
