#include "brep/overlap.h"

#include "brep/prepared_shape.h"

#include "clearance/shape_io.h"

#include <BRepAlgoAPI_Common.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <Message_ProgressIndicator.hxx>
#include <Standard_Failure.hxx>
#include <TopTools_ListOfShape.hxx>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace clearance::brep {

namespace {

// Asks the Boolean to stop once its time is up (OCCT polls UserBreak between steps).
class Deadline : public Message_ProgressIndicator {
 public:
  explicit Deadline(double seconds)
      : end_(std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                     std::chrono::duration<double>(seconds))) {}
  Standard_Boolean UserBreak() override { return std::chrono::steady_clock::now() > end_; }
  void Show(const Message_ProgressScope&, const Standard_Boolean) override {}

 private:
  std::chrono::steady_clock::time_point end_;
};

}  // namespace

Overlap common_volume(const TopoDS_Shape& a, const TopoDS_Shape& b, double fuzzy, double seconds) {
  Overlap out;
  try {
    Handle(Deadline) deadline = new Deadline(seconds);
    BRepAlgoAPI_Common common;
    TopTools_ListOfShape arguments, tools;
    arguments.Append(a);
    tools.Append(b);
    common.SetArguments(arguments);
    common.SetTools(tools);
    common.SetFuzzyValue(fuzzy);
    common.Build(deadline->Start());
    if (deadline->UserBreak()) {
      char line[96];
      std::snprintf(line, sizeof line, "the Boolean common ran past its %.3g s and was stopped", seconds);
      out.problem = line;
    } else if (!common.IsDone() || common.HasErrors()) {
      out.problem = "the Boolean common failed";
    } else {
      GProp_GProps props;
      BRepGProp::VolumeProperties(common.Shape(), props);
      out.volume = std::max(0.0, props.Mass());
      out.common = common.Shape();
    }
  } catch (const Standard_Failure& e) {
    out.problem = std::string("the Boolean common failed: ") + e.GetMessageString();
  }
  return out;
}

CommonPiece common_piece(const TopoDS_Shape& a, const std::array<double, 12>& ma, const TopoDS_Shape& b,
                         const std::array<double, 12>& mb, double fuzzy, double seconds) {
  CommonPiece out;
  try {
    const Overlap o = common_volume(placed_shape(a, ma), placed_shape(b, mb), fuzzy, seconds);
    out.volume = o.volume;
    out.problem = o.problem;
    if (!o.common.IsNull()) out.mesh = tessellate(o.common);
  } catch (const Standard_Failure& e) {
    out.problem = std::string("the Boolean common failed: ") + e.GetMessageString();
  }
  return out;
}

}  // namespace clearance::brep
