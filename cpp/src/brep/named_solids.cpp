#include "clearance/shape_io.h"

#include <IFSelect_ReturnStatus.hxx>
#include <STEPCAFControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TCollection_AsciiString.hxx>
#include <TDF_Label.hxx>
#include <TDF_LabelSequence.hxx>
#include <TDataStd_Name.hxx>
#include <TDocStd_Document.hxx>
#include <TopAbs_ShapeEnum.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <gp_Trsf.hxx>
#include <XCAFApp_Application.hxx>
#include <XCAFDoc_DocumentTool.hxx>
#include <XCAFDoc_ShapeTool.hxx>
#include <algorithm>
#include <cmath>
#include <map>

#include "clearance/errors.h"

namespace clearance::brep {

namespace {

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? std::string() : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string label_name(const TDF_Label& label) {
  Handle(TDataStd_Name) name;
  if (!label.FindAttribute(TDataStd_Name::GetID(), name)) return "";
  return TCollection_AsciiString(name->Get()).ToCString();
}

// A rigid location as the 12 numbers of x' = R x + t; false for one that scales.
bool rigid_motion(const TopLoc_Location& where, std::array<double, 12>& out) {
  const gp_Trsf t = where.Transformation();
  if (std::fabs(t.ScaleFactor() - 1.0) > 1e-12) return false;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[3 * i + j] = t.Value(i + 1, j + 1);
    out[9 + i] = t.Value(i + 1, 4);
  }
  return true;
}

// The solids met so far, each with the index in the output of the first that is it.
struct Instances {
  TopTools_IndexedMapOfShape shapes;
  std::vector<int> first;  // first[k - 1]: the output index of shapes(k)
};

// A shape's solids under one name, at `where`: the name itself for one solid,
// "/SolidN" for several; a shape without solids (shells, faces) is one part.
// A solid met before (the same product again) is an instance of the first.
void add_solids(const std::string& name, const TopoDS_Shape& shape, const TopLoc_Location& where,
                Instances& seen, std::vector<NamedSolid>& out) {
  std::vector<TopoDS_Shape> solids;
  for (TopExp_Explorer e(shape, TopAbs_SOLID); e.More(); e.Next()) solids.push_back(e.Current());
  if (solids.empty() && !shape.IsNull()) solids.push_back(shape);
  for (size_t i = 0; i < solids.size(); ++i) {
    NamedSolid s;
    s.name = solids.size() == 1 ? name : (name.empty() ? "" : name + "/") + "Solid" + std::to_string(i + 1);
    s.shape = solids[i];
    if (!rigid_motion(where, s.placement)) {  // a scaled instance: placed in its own geometry, never shared
      s.shape = solids[i].Moved(where);
      rigid_motion(TopLoc_Location(), s.placement);
      s.instance_of = int(out.size());
      out.push_back(s);
      continue;
    }
    const int known = seen.shapes.FindIndex(solids[i]);
    if (known > 0) {
      s.instance_of = seen.first[known - 1];
    } else {
      s.instance_of = int(out.size());
      seen.shapes.Add(solids[i]);
      seen.first.push_back(s.instance_of);
    }
    out.push_back(s);
  }
}

// The solids of a product (a part, or an assembly of components referring to
// products), placed at `where` and named below `path`.
void walk_product(const TDF_Label& product, const TopLoc_Location& where, const std::string& path,
                  Instances& seen, std::vector<NamedSolid>& out) {
  if (!XCAFDoc_ShapeTool::IsAssembly(product)) {
    add_solids(path, XCAFDoc_ShapeTool::GetShape(product), where, seen, out);
    return;
  }
  struct Component {
    TDF_Label product;
    TopLoc_Location location;
    std::string name;
  };
  TDF_LabelSequence labels;
  XCAFDoc_ShapeTool::GetComponents(product, labels, false);
  std::vector<Component> components;
  std::map<std::string, int> count, used;
  for (Standard_Integer i = 1; i <= labels.Length(); ++i) {
    TDF_Label referred;
    if (!XCAFDoc_ShapeTool::GetReferredShape(labels.Value(i), referred)) continue;
    std::string name = label_name(referred);
    components.push_back({referred, XCAFDoc_ShapeTool::GetLocation(labels.Value(i)), name.empty() ? "part" : name});
    ++count[components.back().name];
  }
  for (const Component& c : components) {
    const std::string step = count[c.name] > 1 ? c.name + "[" + std::to_string(used[c.name]++) + "]" : c.name;
    walk_product(c.product, where * c.location, path + "/" + step, seen, out);
  }
}

std::vector<NamedSolid> step_products(const std::string& path) {
  Handle(XCAFApp_Application) app = XCAFApp_Application::GetApplication();
  Handle(TDocStd_Document) doc;
  app->NewDocument("MDTV-XCAF", doc);
  std::vector<NamedSolid> out;
  try {
    STEPCAFControl_Reader reader;
    reader.SetNameMode(true);
    reader.SetColorMode(false);
    reader.SetLayerMode(false);
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone || !reader.Transfer(doc))
      throw InputError("cannot read " + path + ": not a valid STEP file");
    const Handle(XCAFDoc_ShapeTool) tool = XCAFDoc_DocumentTool::ShapeTool(doc->Main());
    TDF_LabelSequence roots;
    tool->GetFreeShapes(roots);
    Instances seen;
    for (Standard_Integer i = 1; i <= roots.Length(); ++i) {
      const std::string name = label_name(roots.Value(i));
      walk_product(roots.Value(i), TopLoc_Location(), name.empty() ? "part" : name, seen, out);
    }
  } catch (const Standard_Failure& e) {
    app->Close(doc);
    throw InputError("cannot read " + path + ": " + e.GetMessageString());
  } catch (...) {
    app->Close(doc);
    throw;
  }
  app->Close(doc);
  return out;
}

}  // namespace

std::vector<NamedSolid> read_named_solids_file(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == "step" || ext == "stp") {
    read_shape_file(path);  // the plain reader's checks and errors first (a missing or invalid file)
    std::vector<NamedSolid> named = step_products(path);
    if (!named.empty()) return named;
  }
  std::vector<NamedSolid> out;
  Instances seen;
  add_solids("", read_shape_file(path), TopLoc_Location(), seen, out);
  return out;
}

}  // namespace clearance::brep
