#include "vtkMFTetrahedralize.h"

#include "vtkMFTetMeshConversion.h"

#include "mfError.h"
#include "mfMeshingInput.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#ifndef TETLIBRARY
#define TETLIBRARY
#endif
#include <tetgen.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkMFTetrahedralize);

namespace {
// tetgenio frees its arrays with delete[], so every list handed to it is allocated with new[].
void addFacet(tetgenio::facet& facet, const vtkIdType* ids, int count)
{
  facet.numberofpolygons = 1;
  facet.polygonlist = new tetgenio::polygon[1];
  facet.numberofholes = 0;
  facet.holelist = nullptr;
  tetgenio::polygon& polygon = facet.polygonlist[0];
  polygon.numberofvertices = count;
  polygon.vertexlist = new int[count];
  for (int k = 0; k < count; ++k) {
    polygon.vertexlist[k] = static_cast<int>(ids[k]);
  }
}

void fillBox(const double b[6], tetgenio& in)
{
  in.numberofpoints = 8;
  in.pointlist = new REAL[24];
  for (int i = 0; i < 8; ++i) {
    in.pointlist[3 * i + 0] = b[(i & 1) ? 1 : 0];
    in.pointlist[3 * i + 1] = b[(i & 2) ? 3 : 2];
    in.pointlist[3 * i + 2] = b[(i & 4) ? 5 : 4];
  }
  // Corner i has bits (x, y, z); each face lists its corners in cyclic order.
  static const vtkIdType faces[6][4] = {
    {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  in.numberoffacets = 6;
  in.facetlist = new tetgenio::facet[6];
  in.facetmarkerlist = new int[6];
  for (int f = 0; f < 6; ++f) {
    addFacet(in.facetlist[f], faces[f], 4);
    in.facetmarkerlist[f] = f + 1;
  }
}

// The surface as the kernel's checks and TetGen take it; InputError on a bad polygon.
void readSurface(vtkPolyData* surface,
                 std::vector<Eigen::Vector3d>& points,
                 std::vector<std::vector<int>>& polygons)
{
  const vtkIdType numPoints = surface->GetNumberOfPoints();
  vtkCellArray* polys = surface->GetPolys();
  const vtkIdType numPolys = polys ? polys->GetNumberOfCells() : 0;
  if (numPoints < 4 || numPolys < 4) {
    std::ostringstream msg;
    msg << "the input surface has " << numPoints << " points and " << numPolys
        << " polygons; a closed surface needs at least 4 of each";
    throw mf::InputError(msg.str());
  }
  if (numPoints > std::numeric_limits<int>::max() / 3 ||
      numPolys > std::numeric_limits<int>::max()) {
    throw mf::InputError("the input surface is too large for TetGen (more than 2^31 entries)");
  }
  points.resize(static_cast<std::size_t>(numPoints));
  for (vtkIdType i = 0; i < numPoints; ++i) {
    surface->GetPoint(i, points[i].data());
    if (!points[i].allFinite()) {
      std::ostringstream msg;
      msg << "surface point " << i << " has a non-finite coordinate";
      throw mf::InputError(msg.str());
    }
  }
  polygons.clear();
  polygons.reserve(static_cast<std::size_t>(numPolys));
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  vtkIdType f = 0;
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++f) {
    vtkIdType count;
    const vtkIdType* ids;
    it->GetCurrentCell(count, ids);
    if (count < 3) {
      std::ostringstream msg;
      msg << "surface polygon " << f << " has " << count << " points";
      throw mf::InputError(msg.str());
    }
    // VTK's readers do not validate connectivity, and TetGen would index its point list with
    // these ids unchecked.
    for (vtkIdType k = 0; k < count; ++k) {
      if (ids[k] < 0 || ids[k] >= numPoints) {
        std::ostringstream msg;
        msg << "surface polygon " << f << " refers to point " << ids[k] << ", outside [0, "
            << numPoints << ")";
        throw mf::InputError(msg.str());
      }
    }
    polygons.emplace_back(ids, ids + count);
  }
}

void fillSurface(const std::vector<Eigen::Vector3d>& points,
                 const std::vector<std::vector<int>>& polygons,
                 tetgenio& in)
{
  in.numberofpoints = static_cast<int>(points.size());
  in.pointlist = new REAL[3 * points.size()];
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      in.pointlist[3 * i + k] = points[i][k];
    }
  }
  in.numberoffacets = static_cast<int>(polygons.size());
  in.facetlist = new tetgenio::facet[polygons.size()];
  in.facetmarkerlist = new int[polygons.size()];
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    std::vector<vtkIdType> ids(polygons[f].begin(), polygons[f].end());
    addFacet(in.facetlist[f], ids.data(), static_cast<int>(ids.size()));
    in.facetmarkerlist[f] = 1;
  }
}

const char* tetgenErrorText(int code)
{
  switch (code) {
    case 1:
      return "out of memory";
    case 2:
      return "internal error";
    case 3:
      return "the surface self-intersects";
    case 4:
      return "a very small input feature was detected";
    case 5:
      return "two very close input facets were detected";
    case 10:
      return "invalid input (is the surface closed?)";
    default:
      return "unknown error";
  }
}
} // namespace

vtkMFTetrahedralize::vtkMFTetrahedralize()
{
  this->SetNumberOfInputPorts(1);
}

int vtkMFTetrahedralize::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkMFTetrahedralize::RequestData(vtkInformation*,
                                     vtkInformationVector** inputVector,
                                     vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector);
  vtkPolyData* surface =
    this->GetNumberOfInputConnections(0) > 0 ? vtkPolyData::GetData(inputVector[0]) : nullptr;

  if (!std::isfinite(this->MaxVolume) || !std::isfinite(this->RadiusEdgeRatio)) {
    vtkErrorMacro("MaxVolume and RadiusEdgeRatio must be finite.");
    return 0;
  }
  if (this->RadiusEdgeRatio > 0.0 && this->RadiusEdgeRatio < 1.1) {
    vtkErrorMacro("RadiusEdgeRatio " << this->RadiusEdgeRatio
                                     << " is below 1.1; TetGen may not terminate.");
    return 0;
  }
  if (!surface) {
    const double* b = this->Bounds;
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(b[2 * k]) || !std::isfinite(b[2 * k + 1]) || !(b[2 * k] < b[2 * k + 1])) {
        vtkErrorMacro("Bounds must satisfy min < max on every axis; axis "
                      << k << " has [" << b[2 * k] << ", " << b[2 * k + 1] << "].");
        return 0;
      }
    }
    if (this->MaxVolume > 0.0) {
      const double cells = (b[1] - b[0]) * (b[3] - b[2]) * (b[5] - b[4]) / this->MaxVolume;
      if (cells > 5.0e7) {
        vtkErrorMacro("MaxVolume " << this->MaxVolume << " would create more than " << cells
                                   << " tets; refusing.");
        return 0;
      }
    }
  }

  tetgenio in, out;
  in.firstnumber = 0;
  try {
    if (surface) {
      // TetGen segfaulted on self-intersecting surfaces and meshed open ones into nothing.
      std::vector<Eigen::Vector3d> points;
      std::vector<std::vector<int>> polygons;
      readSurface(surface, points, polygons);
      Eigen::Vector3d lower = points[0], upper = points[0];
      for (const Eigen::Vector3d& p : points) {
        lower = lower.cwiseMin(p);
        upper = upper.cwiseMax(p);
      }
      mf::requireMeshableExtent(lower, upper, "the surface's bounding box");
      mf::requireClosedSurface(points, polygons);
      fillSurface(points, polygons, in);
    } else {
      const double* b = this->Bounds;
      mf::requireMeshableExtent(
        Eigen::Vector3d(b[0], b[2], b[4]), Eigen::Vector3d(b[1], b[3], b[5]), "the box");
      fillBox(this->Bounds, in);
    }
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  this->UpdateProgress(0.1);

  // p: piecewise linear complex, Q: quiet, q: quality, a: volume bound.
  std::string switches = "pQ";
  char buffer[64];
  if (this->RadiusEdgeRatio > 0.0) {
    std::snprintf(buffer, sizeof(buffer), "q%.17g", this->RadiusEdgeRatio);
    switches += buffer;
  }
  if (this->MaxVolume > 0.0) {
    std::snprintf(buffer, sizeof(buffer), "a%.17g", this->MaxVolume);
    switches += buffer;
  }
  try {
    tetrahedralize(const_cast<char*>(switches.c_str()), &in, &out);
  } catch (int code) {
    vtkErrorMacro("TetGen failed (code " << code << "): " << tetgenErrorText(code) << ".");
    return 0;
  }
  this->UpdateProgress(0.8);
  if (out.numberoftetrahedra <= 0 || out.numberofcorners != 4) {
    vtkErrorMacro("TetGen produced no linear tetrahedra.");
    return 0;
  }

  std::vector<Eigen::Vector3d> points(static_cast<std::size_t>(out.numberofpoints));
  for (int i = 0; i < out.numberofpoints; ++i) {
    points[i] = Eigen::Vector3d(out.pointlist + 3 * i);
  }
  std::vector<std::array<int, 4>> tets(static_cast<std::size_t>(out.numberoftetrahedra));
  for (int c = 0; c < out.numberoftetrahedra; ++c) {
    for (int k = 0; k < 4; ++k) {
      tets[c][k] = out.tetrahedronlist[4 * c + k] - out.firstnumber;
    }
  }
  try {
    mfvtk::fromTetMesh(mf::TetMesh::create(std::move(points), std::move(tets)), output);
  } catch (const mf::InputError& e) {
    vtkErrorMacro("TetGen output is invalid: " << e.what());
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMFTetrahedralize::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Bounds: (" << this->Bounds[0] << ", " << this->Bounds[1] << ", "
     << this->Bounds[2] << ", " << this->Bounds[3] << ", " << this->Bounds[4] << ", "
     << this->Bounds[5] << ")\n";
  os << indent << "MaxVolume: " << this->MaxVolume << "\n";
  os << indent << "RadiusEdgeRatio: " << this->RadiusEdgeRatio << "\n";
}
