/* The 4-ary AABB hierarchy per face in mip-map layout (paper Fig. 10): level 0
 * holds the leaves (nu x nv), each next level ceil(n/2) per direction, up to
 * one root. Parent (i, j) covers children (2i..2i+1, 2j..2j+1) of the level below. */
#ifndef CLEARANCE_HIERARCHY_H
#define CLEARANCE_HIERARCHY_H
#include "prelude.h"
#include "cell_bounds.h"

/* One face's step from a level to the next: where both levels start in the node array, their sizes. */
typedef struct {
  int child, child_nu, child_nv;
  int parent, parent_nu, parent_nv;
} LevelLink;

FN void build_parent_at(GLOBAL const LevelLink* links, int nlinks, GLOBAL const int* parent_first,
                        GLOBAL Box* nodes, int g) {
  int k = face_of(parent_first, nlinks, g);
  LevelLink l = links[k];
  int li = g - parent_first[k], i = li / l.parent_nv, j = li % l.parent_nv;
  Box b = empty_box();
  for (int a = 0; a < 2; ++a)
    for (int c = 0; c < 2; ++c) {
      int ci = 2 * i + a, cj = 2 * j + c;
      if (ci < l.child_nu && cj < l.child_nv) b = box_union(b, nodes[l.child + ci * l.child_nv + cj]);
    }
  nodes[l.parent + li] = b;
}

/* children[4n..4n+3]: the non-empty children of node n, -1 padded; a leaf has none.
 * Element i of expand_pairs: the children pairs of pair i (a leaf stands for
 * itself), in 16 slots of 2 ints, -1 where a slot is unused. */
FN void expand_pair_at(GLOBAL const int* children_a, GLOBAL const int* children_b, GLOBAL const int* pairs,
                       GLOBAL int* out, int i) {
  int a = pairs[2 * i], b = pairs[2 * i + 1];
  int ca[4], cb[4];
  for (int k = 0; k < 4; ++k) { ca[k] = children_a[4 * a + k]; cb[k] = children_b[4 * b + k]; }
  if (ca[0] < 0) ca[0] = a;
  if (cb[0] < 0) cb[0] = b;
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y) {
      int slot = 2 * (16 * i + 4 * x + y), ok = ca[x] >= 0 && cb[y] >= 0;
      out[slot] = ok ? ca[x] : -1;
      out[slot + 1] = ok ? cb[y] : -1;
    }
}

#endif
