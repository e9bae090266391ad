// metricfields connection: per-tet curl of A and the connection W (vtkMFConnection).
#include "mfcli.h"
#include "mfcliOptions.h"
#include "mfcliSteps.h"

#include "vtkMFConnection.h"

#include "mfConnection.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace {
// Largest absolute entry over all tuples of an array.
double maxAbs(vtkDataArray* array)
{
  double m = 0.0;
  for (int c = 0; c < array->GetNumberOfComponents(); ++c) {
    double range[2];
    array->GetRange(range, c);
    m = std::max({m, std::abs(range[0]), std::abs(range[1])});
  }
  return m;
}

std::string runConnection(const mfcli::Arguments& args)
{
  const std::string output = args.required("-o");
  args.expectPositional(1, "an input mesh with the point array MetricSqrt");
  const mf::ConnectionScheme scheme = mfcli::scheme(args);
  vtkNew<vtkMFConnection> filter;
  filter->SetScheme(static_cast<int>(scheme));
  filter->SetInputData(mfcli::readMesh(args.positional[0]));
  vtkUnstructuredGrid* result = mfcli::runStep<vtkUnstructuredGrid>(filter, "connection", output);
  std::ostringstream summary;
  summary << "connection: scheme " << mf::connectionSchemeName(scheme) << " on "
          << result->GetNumberOfCells()
          << " tets; max |curl A| = " << maxAbs(result->GetCellData()->GetArray("CurlMetricSqrt"))
          << ", max |W| at centroids = " << maxAbs(result->GetCellData()->GetArray("ConnectionW"))
          << ", at vertices (recovered) = "
          << maxAbs(result->GetPointData()->GetArray("ConnectionWRecovered")) << " -> " << output;
  return summary.str();
}

mfcli::Registrar registrar(
  {"connection",
   "connection W of the metric: cell arrays CurlMetricSqrt, ConnectionW; point array "
   "ConnectionWRecovered",
   "  metricfields connection IN.vtu [--scheme NAME] -o OUT.vtu",
   {
     mfcli::schemeOption(),
     {"-o", 1, "OUT", "output mesh (.vtu or .vtk)"},
   },
   runConnection});
} // namespace
