// One side of a query, the node type that the traversal and the refinement walk:
// a prepared body, whose nodes are its faces' hierarchies (paper sec. 3.1), or a
// query point, a tree of one node whose only leaf is the point. What differs
// between the two lives here, so the stages above never ask which one they have.
#pragma once

#include <vector>

#include "clearance/distance.h"
#include "prepare/body.h"
#include "compute/motion.h"
#include "query/refinement/patch.h"

namespace clearance {

class Side {
 public:
  virtual ~Side() = default;

  // The prepared body, or nullptr for a query point (the polish's convention, PolishPoint).
  virtual const Body* body() const = 0;

  // The nodes: placed boxes, and four children per node (-1: a leaf).
  virtual const std::vector<compute::Box>& boxes() const = 0;
  virtual const std::vector<int>& children() const = 0;
  // The faces' roots in a tree of their own (prepare/face_tree.h): its leaves are the root
  // of each face that kept a point inside its trims.
  virtual const FaceTree& face_tree() const = 0;
  std::vector<int> roots() const;
  // The face under node n (index into model.faces), -1 for the point.
  virtual int face_of_node(int n) const = 0;
  // A real point under node n inside the trims, with its face and parameters, or false.
  virtual bool rep(int n, Vec3& out, int& face, Vec2& st) const = 0;
  // The same point alone: what a search for the nearest pair of them needs.
  virtual bool rep_point(int n, Vec3& out) const = 0;

  // The patch of a leaf node, clipped to its face's trims.
  virtual Patch leaf_patch(int n) const = 0;
  // The disc that holds a leaf node's surface, placed (prepare/leaf_disc.h).
  virtual PlacedDisc leaf_disc(int n) const = 0;
  // False for the point: a patch of zero size, never quartered.
  virtual bool can_split() const = 0;
  // The quarters of a patch, or its halves across the direction its K comes from
  // (split_patch, follow_deviation), in out; their number.
  virtual int split(const Patch& p, Patch out[4], bool follow_deviation) const = 0;
  // Bit k set: corner k of the patch is on the face (inside or on an exact trim).
  // Computed once per patch.
  virtual int corners_on_face(Patch& p) const = 0;

  // The shape lies within this of the model (approximated faces, Face::allowance).
  virtual double allowance() const = 0;
  // World boxes of the elements the model left out (Model::failed), rounded outward.
  virtual std::vector<compute::Box> left_out_boxes() const = 0;
  // A face on an elementary surface (the continua's bounds apply); the point counts as one.
  virtual bool has_analytic() const = 0;

  // The witness at a point of face `face` at our parameters st.
  virtual Witness witness(int face, Vec2 st, Vec3 point) const = 0;
  // The final witness's element: the vertex or edge of its face it sits on, if any.
  virtual void name_element(Witness& w) const = 0;

  // The world box of everything on this side: the union of its faces' root boxes, the
  // face tree's top box.
  compute::Box world_box() const;
};

class BodySide final : public Side {
 public:
  explicit BodySide(const Body& body) : b_(body) {}
  const Body* body() const override { return &b_; }
  const std::vector<compute::Box>& boxes() const override { return b_.hierarchy().placed; }
  const std::vector<int>& children() const override { return b_.tables().children; }
  const FaceTree& face_tree() const override { return b_.hierarchy().face_tree; }
  int face_of_node(int n) const override;
  // Node n of face fi's tree as a leaf: its cell's index in the grid's classes, or -1
  // where n is an inner node (a face's leaves come first in its nodes).
  int leaf_cell(int n, int fi) const {
    const compute::FaceTable& f = b_.tables().faces[fi];
    return n - f.node < f.nu * f.nv ? f.cell + n - f.node : -1;
  }
  bool rep(int n, Vec3& out, int& face, Vec2& st) const override;
  bool rep_point(int n, Vec3& out) const override {
    const int g = b_.hierarchy().node_rep[n];
    if (g < 0) return false;
    out = place(b_.placement(), {b_.grid().points[3 * g], b_.grid().points[3 * g + 1], b_.grid().points[3 * g + 2]});
    return true;
  }
  Patch leaf_patch(int n) const override;
  PlacedDisc leaf_disc(int n) const override;
  bool can_split() const override { return true; }
  int split(const Patch& p, Patch out[4], bool follow_deviation) const override {
    return split_patch(b_, p, out, follow_deviation);
  }
  int corners_on_face(Patch& p) const override;
  double allowance() const override { return b_.allowance(); }
  std::vector<compute::Box> left_out_boxes() const override;
  bool has_analytic() const override;
  Witness witness(int face, Vec2 st, Vec3 point) const override;
  void name_element(Witness& w) const override;

 private:
  const Body& b_;
};

class PointSide final : public Side {
 public:
  explicit PointSide(const Vec3& point);  // throws InputError for a NaN or infinite coordinate
  const Body* body() const override { return nullptr; }
  const std::vector<compute::Box>& boxes() const override { return box_; }
  const std::vector<int>& children() const override { return children_; }
  const FaceTree& face_tree() const override { return tree_; }
  int face_of_node(int) const override { return -1; }
  bool rep(int, Vec3& out, int& face, Vec2&) const override;
  bool rep_point(int, Vec3& out) const override {
    out = point_;
    return true;
  }
  Patch leaf_patch(int) const override;
  PlacedDisc leaf_disc(int) const override { return {point_, {1, 0, 0}, 0, 0, nullptr}; }
  bool can_split() const override { return false; }
  int split(const Patch&, Patch[4], bool) const override { return 0; }
  int corners_on_face(Patch& p) const override { return p.corners_on_face = 15; }
  double allowance() const override { return 0; }
  std::vector<compute::Box> left_out_boxes() const override { return {}; }
  bool has_analytic() const override { return true; }
  Witness witness(int, Vec2, Vec3 point) const override;
  void name_element(Witness&) const override {}

 private:
  Vec3 point_;
  std::vector<compute::Box> box_;  // the point's outward-rounded box
  std::vector<int> children_{-1, -1, -1, -1};
  FaceTree tree_;  // one leaf: the point
};

}  // namespace clearance
