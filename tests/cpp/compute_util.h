// Helpers for the compute-layer tests: the backends to compare, bodies
// prepared on each, and the models to run over.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "brep/model_from_shape.h"
#include "clearance/shape_io.h"
#include "compute/select.h"
#include "models.h"
#include "prepare/body.h"

namespace clearance::test {

// "cpu" always; "opencl" when an OpenCL device is usable here.
inline std::vector<std::string> available_devices() {
  std::vector<std::string> out{"cpu"};
  try {
    compute::select_backend("opencl");
    out.push_back("opencl");
  } catch (const std::exception&) {
  }
  return out;
}

// A cell's or patch's piecewise-linear interpolant at local (a, b) in [0, 1]^2: its
// triangles (p00, p10, p11) and (p00, p11, p01), which K bounds the surface's distance from.
inline Vec3 interpolant(const Vec3& p00, const Vec3& p10, const Vec3& p01, const Vec3& p11, double a, double b) {
  return a >= b ? p00 + a * (p10 - p00) + b * (p11 - p10) : p00 + b * (p01 - p00) + a * (p11 - p01);
}

inline std::shared_ptr<Body> prepare_on(const Model& m, const std::string& device, PrepareOptions o = {}) {
  o.device = device;
  return prepare(m, o);
}

// A model of random NURBS faces without trims (the whole rectangle is the face).
inline Model random_model(int faces, unsigned seed, int max_degree = 7) {
  std::mt19937 rng(seed);
  Model m;
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (int i = 0; i < faces; ++i) {
    Face f;
    f.id = i + 1;
    f.surface_type = "BSpline";
    f.surface = random_surface(rng, max_degree, i % 3 != 0);
    for (const Vec4& P : f.surface.poles) {
      const Vec3 p = (1.0 / P.w) * P.xyz();
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = max(hi, p);
    }
    m.faces.push_back(std::move(f));
  }
  m.face_count = faces;
  m.size = norm(hi - lo);
  return m;
}

// Named models: generated shapes, bundled files and (with shared) ../shared/models.
inline std::vector<std::pair<std::string, Model>> test_models(bool shared) {
  std::vector<std::pair<std::string, Model>> out;
  for (const NamedShape& s : generated_shapes()) out.push_back({s.name, brep::model_from_shape(s.shape)});
  out.push_back({"free edges and a vertex", brep::model_from_shape(free_elements_shape())});
  for (const std::string& p : bundled_model_files()) out.push_back({p, brep::model_from_shape(brep::read_shape_file(p))});
  if (shared)
    for (const std::string& p : shared_model_files()) out.push_back({p, brep::model_from_shape(brep::read_shape_file(p))});
  return out;
}

// The rotation by th about the unit axis a (Rodrigues), then the translation t.
inline compute::Motion turn(const Vec3& a, double th, const Vec3& t) {
  const double c = std::cos(th), s = std::sin(th), C = 1 - c;
  return {c + a.x * a.x * C,       a.x * a.y * C - a.z * s, a.x * a.z * C + a.y * s,
          a.y * a.x * C + a.z * s, c + a.y * a.y * C,       a.y * a.z * C - a.x * s,
          a.z * a.x * C - a.y * s, a.z * a.y * C + a.x * s, c + a.z * a.z * C,
          t.x,                     t.y,                     t.z};
}

// A random rigid motion: rotation about a random axis, translation within `reach`.
inline compute::Motion random_motion(std::mt19937& rng, double reach) {
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), t(-reach, reach);
  Vec3 a{n(rng), n(rng), n(rng)};
  a = (1.0 / norm(a)) * a;
  const double th = angle(rng);
  const double tx = t(rng), ty = t(rng), tz = t(rng);
  return turn(a, th, {tx, ty, tz});
}

inline Vec3 moved(const compute::Motion& m, const Vec3& p) {
  return {m[0] * p.x + m[1] * p.y + m[2] * p.z + m[9], m[3] * p.x + m[4] * p.y + m[5] * p.z + m[10],
          m[6] * p.x + m[7] * p.y + m[8] * p.z + m[11]};
}

inline bool contains(const compute::Box& b, const Vec3& p) {
  return b.lo[0] <= p.x && p.x <= b.hi[0] && b.lo[1] <= p.y && p.y <= b.hi[1] && b.lo[2] <= p.z && p.z <= b.hi[2];
}

// Cell parameters of face fi, cell (i, j).
inline void cell_range(const Body& b, int fi, int i, int j, double& u0, double& u1, double& v0, double& v1) {
  const auto& f = b.tables().faces[fi];
  u0 = b.tables().lines[f.lines_u + i]; u1 = b.tables().lines[f.lines_u + i + 1];
  v0 = b.tables().lines[f.lines_v + j]; v1 = b.tables().lines[f.lines_v + j + 1];
}

}  // namespace clearance::test
