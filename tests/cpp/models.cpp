#include "models.h"
#include "spiked_plane.h"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRep_Builder.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <Geom_BezierCurve.hxx>
#include <Geom_Circle.hxx>
#include <Geom_Hyperbola.hxx>
#include <Geom_Line.hxx>
#include <Geom_OffsetCurve.hxx>
#include <Geom_Parabola.hxx>
#include <TopoDS_Compound.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <Geom_Plane.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_BezierSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_Ellipse.hxx>
#include <Geom_OffsetSurface.hxx>
#include <Geom_SurfaceOfLinearExtrusion.hxx>
#include <Geom_SurfaceOfRevolution.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_Printer.hxx>
#include <STEPControl_Writer.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

#include "clearance/shape_io.h"

namespace clearance::test {

namespace fs = std::filesystem;

namespace {

TopoDS_Shape face_of(const Handle(Geom_Surface)& s, double u0, double u1, double v0, double v1) {
  return BRepBuilderAPI_MakeFace(s, u0, u1, v0, v1, 1e-7).Face();
}

Handle(Geom_BSplineSurface) wavy_bspline(bool rational, bool periodic) {
  const int n = 7, m = 6;
  TColgp_Array2OfPnt poles(1, n, 1, m);
  TColStd_Array2OfReal weights(1, n, 1, m);
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= m; ++j) {
      poles(i, j) = gp_Pnt(10.0 * i, 8.0 * j, 3.0 * std::sin(i * 1.3) * std::cos(j * 0.7));
      weights(i, j) = rational ? 0.5 + 0.25 * ((i * 3 + j) % 5) : 1.0;
    }
  if (periodic) {
    // Periodic in u: 7 distinct poles on a closed tube-like loop.
    for (int i = 1; i <= n; ++i)
      for (int j = 1; j <= m; ++j) {
        const double a = 2 * M_PI * (i - 1) / n;
        poles(i, j) = gp_Pnt(20 * std::cos(a), 20 * std::sin(a) + (j % 2), 7.0 * j);
      }
    TColStd_Array1OfReal uk(1, n + 1), vk(1, 3);
    TColStd_Array1OfInteger um(1, n + 1), vm(1, 3);
    for (int i = 1; i <= n + 1; ++i) { uk(i) = i - 1; um(i) = 1; }
    vk(1) = 0; vk(2) = 0.4; vk(3) = 1; vm(1) = 4; vm(2) = 2; vm(3) = 4;
    return new Geom_BSplineSurface(poles, weights, uk, vk, um, vm, 3, 3, true, false);
  }
  TColStd_Array1OfReal uk(1, 4), vk(1, 4);
  TColStd_Array1OfInteger um(1, 4), vm(1, 4);
  uk(1) = 0; uk(2) = 1.5; uk(3) = 2; uk(4) = 4; um(1) = 4; um(2) = 2; um(3) = 1; um(4) = 4;
  vk(1) = -1; vk(2) = 0.5; vk(3) = 1.2; vk(4) = 2; vm(1) = 3; vm(2) = 1; vm(3) = 2; vm(4) = 3;
  return new Geom_BSplineSurface(poles, weights, uk, vk, um, vm, 3, 2);
}

}  // namespace

TopoDS_Shape free_elements_shape() {
  const gp_Ax2 frame(gp_Pnt(1, 2, 3), gp_Dir(1, 2, 2), gp_Dir(2, -1, 0));
  TColgp_Array1OfPnt poles(1, 5);
  poles(1) = gp_Pnt(0, 0, 0); poles(2) = gp_Pnt(3, 5, 1); poles(3) = gp_Pnt(6, -2, 2);
  poles(4) = gp_Pnt(9, 4, -1); poles(5) = gp_Pnt(12, 0, 0);
  TColStd_Array1OfReal knots(1, 3);
  knots(1) = 0; knots(2) = 0.4; knots(3) = 1;
  TColStd_Array1OfInteger mults(1, 3);
  mults(1) = 4; mults(2) = 1; mults(3) = 4;
  const Handle(Geom_BSplineCurve) spline = new Geom_BSplineCurve(poles, knots, mults, 3);
  TColgp_Array1OfPnt bezier(1, 4);
  bezier(1) = gp_Pnt(-5, 0, 4); bezier(2) = gp_Pnt(-3, 4, 6); bezier(3) = gp_Pnt(0, -3, 5); bezier(4) = gp_Pnt(2, 1, 9);
  TColgp_Array1OfPnt flat(1, 4);  // in z = 7, so that the offset in that plane is defined
  flat(1) = gp_Pnt(0, 0, 7); flat(2) = gp_Pnt(2, 3, 7); flat(3) = gp_Pnt(5, -1, 7); flat(4) = gp_Pnt(8, 2, 7);
  const std::vector<TopoDS_Edge> edges{
      BRepBuilderAPI_MakeEdge(gp_Pnt(-4, -4, -4), gp_Pnt(3, -6, 1)).Edge(),
      BRepBuilderAPI_MakeEdge(new Geom_Circle(frame, 4)).Edge(),
      BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(gp_Pnt(10, 0, 0), gp_Pnt(12, 3, 1), gp_Pnt(11, 6, -2)).Value()).Edge(),
      BRepBuilderAPI_MakeEdge(new Geom_Ellipse(frame, 6, 2.5), 0.3, 4.0).Edge(),
      BRepBuilderAPI_MakeEdge(new Geom_Hyperbola(frame, 3, 2), -1.2, 0.9).Edge(),
      BRepBuilderAPI_MakeEdge(new Geom_Parabola(frame, 1.5), -3, 2).Edge(),
      BRepBuilderAPI_MakeEdge(spline).Edge(),
      BRepBuilderAPI_MakeEdge(new Geom_BezierCurve(bezier)).Edge(),
      BRepBuilderAPI_MakeEdge(new Geom_OffsetCurve(new Geom_BezierCurve(flat), 0.7, gp_Dir(0, 0, 1))).Edge()};
  TopoDS_Compound c;
  BRep_Builder b;
  b.MakeCompound(c);
  for (const TopoDS_Edge& e : edges) b.Add(c, e);
  b.Add(c, BRepBuilderAPI_MakeVertex(gp_Pnt(-2, 7, 3)).Vertex());
  return c;
}

std::vector<NamedShape> generated_shapes() {
  std::vector<NamedShape> out;
  out.push_back({"box", BRepPrimAPI_MakeBox(10, 20, 30).Shape()});
  out.push_back({"cylinder", BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(1, 2, 3), gp_Dir(1, 1, 0)), 5, 12).Shape()});
  out.push_back({"cone", BRepPrimAPI_MakeCone(6, 2, 9).Shape()});
  out.push_back({"sphere", BRepPrimAPI_MakeSphere(gp_Pnt(3, -2, 1), 7).Shape()});
  out.push_back({"sphere_part", BRepPrimAPI_MakeSphere(7, -0.5, 1.2, 4.0).Shape()});
  out.push_back({"torus", BRepPrimAPI_MakeTorus(10, 3).Shape()});

  // Fillets and a through hole: trimmed planes, cylinders, tori with holes and seams.
  TopoDS_Shape block = BRepPrimAPI_MakeBox(gp_Pnt(-20, -15, 0), 40, 30, 10).Shape();
  TopoDS_Shape hole = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(3, 2, -5), gp_Dir(0, 0, 1)), 6, 20).Shape();
  TopoDS_Shape cut = BRepAlgoAPI_Cut(block, hole).Shape();
  BRepFilletAPI_MakeFillet fillet(cut);
  for (TopExp_Explorer e(cut, TopAbs_EDGE); e.More(); e.Next()) fillet.Add(1.5, TopoDS::Edge(e.Current()));
  out.push_back({"block_with_hole", cut});
  out.push_back({"filleted_block", fillet.Shape()});
  TopoDS_Shape fused = BRepAlgoAPI_Fuse(BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, 10), 8).Shape(),
                                        BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 1, 0.3)), 3, 25).Shape()).Shape();
  out.push_back({"sphere_cylinder_fuse", fused});

  // Surfaces of revolution and extrusion, offset, Bezier, B-spline (rational, periodic).
  TColgp_Array1OfPnt profile(1, 5);
  for (int i = 1; i <= 5; ++i) profile(i) = gp_Pnt(4 + std::sin(i), 0, 3.0 * i);
  TColStd_Array1OfReal ck(1, 3);
  TColStd_Array1OfInteger cm(1, 3);
  ck(1) = 0; ck(2) = 0.6; ck(3) = 1; cm(1) = 4; cm(2) = 1; cm(3) = 4;
  Handle(Geom_BSplineCurve) meridian = new Geom_BSplineCurve(profile, ck, cm, 3);
  Handle(Geom_SurfaceOfRevolution) rev = new Geom_SurfaceOfRevolution(meridian, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)));
  out.push_back({"revolution", face_of(rev, 0.3, 5.9, 0, 1)});
  out.push_back({"revolution_full", face_of(rev, 0, 2 * M_PI, 0, 1)});
  Handle(Geom_Ellipse) ellipse = new Geom_Ellipse(gp_Ax2(gp_Pnt(1, 1, 0), gp_Dir(0, 0, 1)), 9, 4);
  out.push_back({"extrusion_ellipse", face_of(new Geom_SurfaceOfLinearExtrusion(ellipse, gp_Dir(0.1, 0, 1)), 0.5, 4.5, -3, 8)});
  out.push_back({"extrusion_bspline", face_of(new Geom_SurfaceOfLinearExtrusion(meridian, gp_Dir(1, 1, 0.2)), 0.1, 0.9, -2, 3)});
  Handle(Geom_CylindricalSurface) cyl = new Geom_CylindricalSurface(gp_Ax3(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 5);
  out.push_back({"offset_cylinder", face_of(new Geom_OffsetSurface(cyl, 1.5), 0.2, 3.0, 0, 10)});
  TColgp_Array2OfPnt bp(1, 4, 1, 3);
  TColStd_Array2OfReal bw(1, 4, 1, 3);
  for (int i = 1; i <= 4; ++i)
    for (int j = 1; j <= 3; ++j) { bp(i, j) = gp_Pnt(i * 5.0, j * 4.0, ((i + j) % 3) * 2.0); bw(i, j) = 1.0 + 0.3 * i * j; }
  Handle(Geom_BezierSurface) bezier = new Geom_BezierSurface(bp, bw);
  out.push_back({"bezier_rational", face_of(bezier, 0, 1, 0, 1)});
  out.push_back({"offset_bezier", face_of(new Geom_OffsetSurface(bezier, 0.8), 0.1, 0.9, 0.05, 0.95)});
  out.push_back({"bspline", face_of(wavy_bspline(false, false), 0, 4, -1, 2)});
  out.push_back({"bspline_rational_part", face_of(wavy_bspline(true, false), 0.7, 3.1, -0.2, 1.6)});
  out.push_back({"bspline_periodic", face_of(wavy_bspline(false, true), 0, 7, 0, 1)});
  out.push_back({"bspline_periodic_shifted", face_of(wavy_bspline(true, true), -1.5, 2.5, 0.1, 0.9)});

  // Adversarial: no law between a hyperbola's NURBS parameter and its own but the
  // hyperbolic one; parabolas; offset curves, which have no exact NURBS form; a trim
  // spike that lives in 2e-5 of its edge's parameter range.
  const gp_Ax2 conic_frame(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1));
  Handle(Geom_Curve) hyperbola = new Geom_TrimmedCurve(new Geom_Hyperbola(conic_frame, 3, 2), -1.4, 1.1);
  out.push_back({"extrusion_hyperbola", face_of(new Geom_SurfaceOfLinearExtrusion(hyperbola, gp_Dir(0, 0.3, 1)), -1.4, 1.1, -2, 5)});
  Handle(Geom_Curve) parabola = new Geom_TrimmedCurve(new Geom_Parabola(gp_Ax2(gp_Pnt(6, 0, 0), gp_Dir(0, 1, 0)), 1.5), -3, 2.5);
  out.push_back({"revolution_parabola", face_of(new Geom_SurfaceOfRevolution(parabola, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1))), 0.2, 4.5, -3, 2.5)});
  Handle(Geom_Curve) offset = new Geom_OffsetCurve(meridian, 0.6, gp_Dir(0, 1, 0));
  out.push_back({"extrusion_offset_curve", face_of(new Geom_SurfaceOfLinearExtrusion(offset, gp_Dir(0, 1, 0.1)), 0.1, 0.9, 0, 6)});
  out.push_back({"plane_with_spike", spiked_plane(1e-4, 30, 0.5, 1e-5)});
  return out;
}

static std::vector<std::string> model_files_in(const fs::path& dir) {
  std::vector<std::string> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs" || ext == ".brep")
      files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> bundled_model_files() { return model_files_in(CLEARANCE_TEST_DATA); }
std::vector<std::string> shared_model_files() { return model_files_in(CLEARANCE_SHARED_MODELS); }

TopoDS_Shape step_round_trip(const TopoDS_Shape& shape, const std::string& name) {
  const fs::path path = fs::temp_directory_path() / ("clearance_test_" + std::to_string(getpid()) + "_" + name + ".step");
  {
    // The writer's statistics go to OCCT's messenger; keep them off the test's output.
    std::vector<Message_Gravity> levels;
    for (Message_SequenceOfPrinters::Iterator it(Message::DefaultMessenger()->Printers()); it.More(); it.Next()) {
      levels.push_back(it.Value()->GetTraceLevel());
      it.Value()->SetTraceLevel(Message_Fail);
    }
    STEPControl_Writer writer;
    const bool written = writer.Transfer(shape, STEPControl_AsIs) == IFSelect_RetDone &&
                         writer.Write(path.c_str()) == IFSelect_RetDone;
    size_t i = 0;
    for (Message_SequenceOfPrinters::Iterator it(Message::DefaultMessenger()->Printers()); it.More() && i < levels.size(); it.Next())
      it.Value()->SetTraceLevel(levels[i++]);
    if (!written) throw std::runtime_error("could not write " + path.string());
  }
  TopoDS_Shape back = brep::read_shape_file(path.string());
  fs::remove(path);
  return back;
}

NurbsSurface uneven_weights_surface() {
  NurbsSurface s;
  s.degree_u = s.degree_v = 3;
  s.count_u = s.count_v = 4;
  s.knots_u = s.knots_v = {0, 0, 0, 0, 1, 1, 1, 1};
  const double w[4] = {0.05, 1, 20, 2};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double ww = w[(i + 2 * j) % 4];
      s.poles.push_back({ww * i, ww * j, ww * 0.3 * ((i + j) % 3), ww});
    }
  s.rational = true;
  return s;
}

NurbsSurface random_surface(std::mt19937& rng, int max_degree, bool rational) {
  std::uniform_int_distribution<int> deg(1, max_degree), extra(0, 4);
  std::uniform_real_distribution<double> coord(-10, 10), weight(0.1, 10), gap(0.2, 2.0);
  NurbsSurface s;
  auto knots = [&](int p, int& count) {
    std::vector<double> k(p + 1, 0.0);
    double x = 0;
    const int interior = extra(rng);
    for (int i = 0; i < interior; ++i) {
      x += gap(rng);
      const int mult = std::uniform_int_distribution<int>(1, p)(rng);  // keeps C0 at least
      k.insert(k.end(), mult, x);
    }
    x += gap(rng);
    k.insert(k.end(), p + 1, x);
    count = int(k.size()) - p - 1;
    return k;
  };
  s.degree_u = deg(rng);
  s.degree_v = deg(rng);
  s.knots_u = knots(s.degree_u, s.count_u);
  s.knots_v = knots(s.degree_v, s.count_v);
  for (int i = 0; i < s.count_u * s.count_v; ++i) {
    const double w = rational ? weight(rng) : 1.0;
    s.poles.push_back({w * coord(rng), w * coord(rng), w * coord(rng), w});
  }
  s.rational = rational;
  return s;
}

}  // namespace clearance::test
