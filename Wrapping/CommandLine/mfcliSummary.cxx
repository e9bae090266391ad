// Shared pieces of the subcommands' summaries (mfcliSummary.h).
#include "mfcliSummary.h"

#include "mfcli.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <sstream>

namespace mfcli {
std::string gridSize(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  std::ostringstream s;
  s << dims[0] << " x " << dims[1] << " x " << dims[2];
  return s.str();
}

long long insideVoxels(vtkImageData* image)
{
  vtkDataArray* mask = image->GetPointData()->GetArray("Mask");
  long long inside = 0;
  for (vtkIdType i = 0; mask && i < mask->GetNumberOfTuples(); ++i) {
    inside += mask->GetTuple1(i) != 0.0 ? 1 : 0;
  }
  return inside;
}

double fieldValue(vtkDataObject* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  if (!array || array->GetNumberOfTuples() < 1) {
    throw Failure(std::string("the result has no field array '") + name + "'");
  }
  return array->GetTuple1(0);
}

std::string frameSummary(vtkImageData* frames)
{
  std::ostringstream s;
  s << gridSize(frames) << " voxels (" << insideVoxels(frames) << " inside), "
    << fieldValue(frames, "Iterations") << " iterations (";
  vtkFieldData* fd = frames->GetFieldData();
  vtkDataArray* ld = fd->GetArray("LevelDimensions");
  vtkDataArray* li = fd->GetArray("LevelIterations");
  for (vtkIdType l = 0; ld && li && l < li->GetNumberOfTuples(); ++l) {
    s << (l ? ", " : "") << ld->GetComponent(l, 0) << "^3: " << li->GetTuple1(l);
  }
  s << "), final energy " << fieldValue(frames, "FinalEnergy");
  if (fieldValue(frames, "Aborted") != 0) {
    s << " (aborted)";
  }
  return s.str();
}

std::string curveSummary(vtkPolyData* curves)
{
  std::ostringstream s;
  s << fieldValue(curves, "NumberOfCurves") << " singular curves ("
    << fieldValue(curves, "Valence3Curves") << " valence 3, "
    << fieldValue(curves, "Valence5Curves") << " valence 5, "
    << fieldValue(curves, "HalfTurnCurves") << " half turn, " << fieldValue(curves, "OtherCurves")
    << " other), " << fieldValue(curves, "Junctions") << " junctions, "
    << fieldValue(curves, "BoundaryEnds") << " boundary ends, "
    << fieldValue(curves, "InteriorEnds") << " interior ends, total length "
    << fieldValue(curves, "TotalLength") << " (staircase " << fieldValue(curves, "TotalRawLength")
    << ")";
  return s.str();
}

std::string singularitySummary(vtkPolyData* curves)
{
  std::ostringstream s;
  s << curveSummary(curves) << ", largest matching residual "
    << std::lround(fieldValue(curves, "MaxResidualAngle") * 180.0 / 3.14159265358979323846)
    << " deg";
  return s.str();
}

std::string tetEdgeSummary(vtkPolyData* curves)
{
  vtkDataArray* counts = curves->GetFieldData()->GetArray("SingularEdges");
  double edges = 0;
  for (int c = 0; counts && c < counts->GetNumberOfComponents(); ++c)
    edges += counts->GetComponent(0, c);
  const double hugging = fieldValue(curves, "BoundaryHuggingEdges");
  const double length = fieldValue(curves, "SingularEdgeLength");
  const double ends = fieldValue(curves, "BoundaryEnds");
  std::ostringstream s;
  s << edges << " singular edges of length " << length << ", "
    << std::lround(edges > 0 ? 100.0 * hugging / edges : 0.0) << " % hugging the boundary ("
    << hugging << "), " << (length > 0 ? ends / length : 0.0)
    << " boundary ends per unit singular edge length";
  return s.str();
}
} // namespace mfcli
