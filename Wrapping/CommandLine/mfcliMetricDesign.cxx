// metricfields metric --design: the metric from a few constraints (vtkMFMetricDesign), and the
// curvature map of any metric (vtkMFMetricCurvature, --curvature).
#include "mfcli.h"
#include "mfcliOptions.h"
#include "mfcliSteps.h"

#include "vtkMFMetricCurvature.h"
#include "vtkMFMetricDesign.h"

#include "mfError.h"
#include "mfMedit.h"
#include "mfMetricDesign.h"
#include "mfTetMesh.h"

#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace {
// The constraint points of a CSV file: per line x y z followed by either a size h (4 numbers),
// h and a stretch dx dy dz ratio (8), or A row-major (12). Commas or blanks separate; empty lines,
// lines starting with '#' and a first line holding letters (a header) are skipped.
vtkSmartPointer<vtkPolyData> readConstraintTable(const std::string& path, int& type)
{
  std::ifstream in(path);
  if (!in) {
    throw mf::InputError("cannot open constraints file '" + path + "'");
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> size, direction, ratio, metricSqrt;
  size->SetName("Size");
  direction->SetName("StretchDirection");
  direction->SetNumberOfComponents(3);
  ratio->SetName("StretchRatio");
  metricSqrt->SetName("MetricSqrt");
  metricSqrt->SetNumberOfComponents(9);
  std::string line;
  int columns = 0, lineNumber = 0;
  while (std::getline(in, line)) {
    ++lineNumber;
    std::replace(line.begin(), line.end(), ',', ' ');
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') {
      continue;
    }
    if (lineNumber == 1 && std::any_of(line.begin(), line.end(), [](unsigned char c) {
          return std::isalpha(c) && c != 'e' && c != 'E';
        })) {
      continue;
    }
    std::istringstream fields(line);
    std::vector<double> v;
    std::string token;
    while (fields >> token) {
      char* end = nullptr;
      const double value = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0' || !std::isfinite(value)) {
        std::ostringstream message;
        message << path << " line " << lineNumber << ": '" << token.substr(0, 40)
                << "' is not a finite number";
        throw mf::InputError(message.str());
      }
      v.push_back(value);
    }
    const int n = static_cast<int>(v.size());
    if ((n != 4 && n != 8 && n != 12) || (columns != 0 && n != columns)) {
      std::ostringstream message;
      message << path << " line " << lineNumber << ": " << n
              << " numbers; expected x y z h (4), x y z h dx dy dz ratio (8) or x y z and A "
                 "row-major (12)"
              << (columns != 0 ? ", the same on every line" : "");
      throw mf::InputError(message.str());
    }
    columns = n;
    points->InsertNextPoint(v[0], v[1], v[2]);
    if (n == 12) {
      metricSqrt->InsertNextTuple(v.data() + 3);
    } else {
      size->InsertNextValue(v[3]);
      if (n == 8) {
        direction->InsertNextTuple(v.data() + 4);
        ratio->InsertNextValue(v[7]);
      }
    }
  }
  if (columns == 0) {
    throw mf::InputError("constraints file '" + path + "' holds no constraint");
  }
  vtkNew<vtkPolyData> result;
  result->SetPoints(points);
  if (columns == 12) {
    result->GetPointData()->AddArray(metricSqrt);
    type = vtkMFMetricDesign::METRIC_SQRT;
  } else {
    result->GetPointData()->AddArray(size);
    if (columns == 8) {
      result->GetPointData()->AddArray(direction);
      result->GetPointData()->AddArray(ratio);
    }
    type = vtkMFMetricDesign::SIZE;
  }
  return result;
}

// Constraint points from a VTK file: the array Size (1 component), MetricSqrt (9) or Metric (g,
// 6 or 9), looked up in that order.
vtkSmartPointer<vtkPolyData> readConstraintData(const std::string& path, int& type)
{
  vtkSmartPointer<vtkDataSet> data;
  if (mfcli::extension(path) == ".vtu") {
    data = mfcli::readMesh(path);
  } else {
    data = mfcli::readSurface(path);
  }
  vtkNew<vtkPolyData> result;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i) {
    points->InsertNextPoint(data->GetPoint(i));
  }
  result->SetPoints(points);
  result->GetPointData()->ShallowCopy(data->GetPointData());
  vtkPointData* pd = result->GetPointData();
  if (pd->GetArray("Size")) {
    type = vtkMFMetricDesign::SIZE;
  } else if (pd->GetArray("MetricSqrt")) {
    type = vtkMFMetricDesign::METRIC_SQRT;
  } else if (pd->GetArray("Metric")) {
    type = vtkMFMetricDesign::METRIC;
  } else {
    throw mf::InputError("constraints file '" + path +
                         "' has no point array Size, MetricSqrt or Metric");
  }
  return result;
}

// Appends the vertices of the surface triangles with Medit reference `reference` as constraints
// of size h, in the representation the other constraints use.
void appendRegion(const std::string& meshPath,
                  int reference,
                  double h,
                  int type,
                  vtkPolyData* constraints)
{
  if (mfcli::extension(meshPath) != ".mesh") {
    throw mfcli::UsageError("--region-size needs a Medit .mesh input (its Triangles carry the "
                            "references)");
  }
  const mf::MeditMesh medit = mf::readMedit(meshPath);
  // Files also list interior faces (material interfaces, or every face): keep the triangles that
  // are boundary faces of the tets.
  std::set<std::array<int, 3>> boundary;
  for (const mf::BoundaryFace& face :
       mf::TetMesh::create(medit.vertices, medit.tetrahedra).boundaryFaces) {
    std::array<int, 3> sorted = face.vertices;
    std::sort(sorted.begin(), sorted.end());
    boundary.insert(sorted);
  }
  std::set<int> vertices;
  for (std::size_t t = 0; t < medit.triangles.size(); ++t) {
    std::array<int, 3> face = medit.triangles[t];
    std::sort(face.begin(), face.end());
    if (medit.triangleRefs[t] == reference && boundary.count(face) > 0) {
      vertices.insert(medit.triangles[t].begin(), medit.triangles[t].end());
    }
  }
  if (vertices.empty()) {
    std::set<int> refs(medit.triangleRefs.begin(), medit.triangleRefs.end());
    std::ostringstream message;
    message << meshPath << " has no boundary triangle with reference " << reference
            << " (references:";
    for (const int r : refs) {
      message << " " << r;
    }
    message << (refs.empty() ? " none, the file has no Triangles" : "") << ")";
    throw mf::InputError(message.str());
  }
  const Eigen::Matrix3d a = mf::stretchedMetricSqrt(h, Eigen::Vector3d::UnitX(), 1.0);
  vtkPointData* pd = constraints->GetPointData();
  for (const int v : vertices) {
    constraints->GetPoints()->InsertNextPoint(medit.vertices[v].data());
    if (type == vtkMFMetricDesign::SIZE) {
      pd->GetArray("Size")->InsertNextTuple1(h);
      if (vtkDataArray* d = pd->GetArray("StretchDirection")) {
        d->InsertNextTuple3(1.0, 0.0, 0.0);
        pd->GetArray("StretchRatio")->InsertNextTuple1(1.0);
      }
    } else {
      double c[9];
      mf::matrixToRowMajor9(type == vtkMFMetricDesign::METRIC ? Eigen::Matrix3d(a * a) : a, c);
      vtkDataArray* m = pd->GetArray(type == vtkMFMetricDesign::METRIC ? "Metric" : "MetricSqrt");
      if (m->GetNumberOfComponents() == 6) {
        const double s[6] = {c[0], c[4], c[8], c[1], c[5], c[2]};
        m->InsertNextTuple(s);
      } else {
        m->InsertNextTuple(c);
      }
    }
  }
}
} // namespace

namespace mfcli {
std::vector<Option> metricDesignOptions()
{
  return {
    {"--design", 1, "MODE", "design A from constraints: harmonic or low-curvature"},
    {"--constraints",
     1,
     "FILE",
     "constraint points: .csv (x y z h [dx dy dz ratio] | x y z A11..A33) or .vtp/.vtu with Size, "
     "MetricSqrt or Metric"},
    {"--boundary-size", 1, "H", "target edge length on the whole boundary"},
    {"--interior-size", 1, "H", "target edge length far from the constraints"},
    {"--region-size", 2, "REF H", "target edge length on the .mesh triangles with reference REF"},
    {"--transition-length",
     1,
     "L",
     "distance over which constraints blend into the interior size (default: bbox diagonal / 10)"},
    {"--grading", 1, "G", "largest growth of the size per unit length (default: none)"},
    {"--curvature", 0, "", "add the curvature map (cell arrays Curvature, CurvatureTensor)"},
  };
}

bool wantsMetricDesign(const Arguments& args)
{
  for (const char* name : {"--design",
                           "--constraints",
                           "--boundary-size",
                           "--interior-size",
                           "--region-size",
                           "--transition-length",
                           "--grading"}) {
    if (args.has(name)) {
      return true;
    }
  }
  return false;
}

std::string configureMetricDesign(const Arguments& args,
                                  const std::string& meshPath,
                                  vtkMFMetricDesign* filter)
{
  for (const char* other :
       {"--preset", "--from-array", "--matrix", "--size-field", "--k", "--is-metric"}) {
    if (args.has(other)) {
      throw UsageError(std::string(other) + " does not combine with metric design (--design, "
                                            "--constraints, --boundary-size, ...)");
    }
  }
  mf::MetricDesignMode mode = mf::MetricDesignMode::Harmonic;
  try {
    if (args.has("--design")) {
      mode = mf::metricDesignModeFromName(args.string("--design"));
    }
  } catch (const mf::InputError& e) {
    throw UsageError(e.what());
  }
  filter->SetMode(static_cast<int>(mode));
  filter->SetBoundarySize(args.real("--boundary-size", 0.0));
  filter->SetInteriorSize(args.real("--interior-size", 0.0));
  filter->SetTransitionLength(args.real("--transition-length", 0.0));
  filter->SetGrading(args.real("--grading", 0.0));
  std::ostringstream what;
  what << mf::metricDesignModeName(mode) << " design";
  vtkSmartPointer<vtkPolyData> constraints;
  int type = vtkMFMetricDesign::SIZE;
  if (args.has("--constraints")) {
    const std::string path = args.string("--constraints");
    constraints =
      extension(path) == ".csv" ? readConstraintTable(path, type) : readConstraintData(path, type);
    what << ", " << constraints->GetNumberOfPoints() << " constraint points";
  }
  if (args.has("--region-size")) {
    const std::vector<double> region = args.reals("--region-size");
    if (region[0] != std::floor(region[0])) {
      throw UsageError("--region-size REF H: REF must be an integer Medit reference");
    }
    if (!constraints) {
      constraints = vtkSmartPointer<vtkPolyData>::New();
      vtkNew<vtkPoints> points;
      points->SetDataTypeToDouble();
      constraints->SetPoints(points);
      vtkNew<vtkDoubleArray> size;
      size->SetName("Size");
      constraints->GetPointData()->AddArray(size);
    }
    const vtkIdType before = constraints->GetNumberOfPoints();
    appendRegion(meshPath, static_cast<int>(region[0]), region[1], type, constraints);
    what << ", region " << region[0] << " (" << constraints->GetNumberOfPoints() - before
         << " vertices) size " << region[1];
  }
  if (filter->GetBoundarySize() > 0.0) {
    what << ", boundary size " << filter->GetBoundarySize();
  }
  if (filter->GetInteriorSize() > 0.0) {
    what << ", interior size " << filter->GetInteriorSize();
  }
  if (filter->GetGrading() > 0.0) {
    what << ", grading " << filter->GetGrading();
  }
  if (constraints) {
    filter->SetConstraintsData(constraints);
    filter->SetConstraintType(type);
    const char* name = type == vtkMFMetricDesign::SIZE          ? "Size"
                       : type == vtkMFMetricDesign::METRIC_SQRT ? "MetricSqrt"
                                                                : "Metric";
    filter->SetInputArrayToProcess(0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name);
  }
  return what.str();
}
} // namespace mfcli
