#include "vtkMFTetSingularities.h"

#include "vtkMFSingularGraphOutput.h"
#include "vtkMFTetMeshConversion.h"

#include "mfError.h"
#include "mfFrameFiles.h"
#include "mfSingularGraph.h"
#include "mfTetSingularities.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMFTetSingularities);

namespace {
std::vector<Eigen::Matrix3d> framesOf(vtkUnstructuredGrid* input, const mf::TetMesh& mesh)
{
  vtkDataArray* frame = input->GetCellData()->GetArray("Frame");
  if (!frame) {
    throw mf::InputError("the tets have no cell array 'Frame' (9 components, row-major F whose "
                         "columns are the frame vectors)");
  }
  return mfvtk::toMatrices(frame, mesh.numberOfTets(), "the cell array Frame");
}

// The .perm rows of the field array FaceMatchings (5 integer components: a b p1 p2 p3).
std::vector<mf::FaceMatching> faceMatchingsOf(vtkUnstructuredGrid* input)
{
  std::vector<mf::FaceMatching> rows;
  vtkDataArray* array = input->GetFieldData()->GetArray("FaceMatchings");
  if (!array)
    return rows;
  if (array->GetNumberOfComponents() != 5) {
    throw mf::InputError("the field array FaceMatchings has " +
                         std::to_string(array->GetNumberOfComponents()) +
                         " components, expected 5 (tet a, tet b, p1, p2, p3)");
  }
  for (vtkIdType r = 0; r < array->GetNumberOfTuples(); ++r) {
    int v[5];
    for (int c = 0; c < 5; ++c) {
      const double x = array->GetComponent(r, c);
      if (!(std::abs(x) < 2e9) || x != std::round(x)) {
        throw mf::InputError("FaceMatchings row " + std::to_string(r) + ": component " +
                             std::to_string(c) + " is not an integer");
      }
      v[c] = static_cast<int>(x);
    }
    rows.push_back({v[0], v[1], {{v[2], v[3], v[4]}}});
  }
  return rows;
}
} // namespace

int vtkMFTetSingularities::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkMFTetSingularities::RequestData(vtkInformation*,
                                       vtkInformationVector** inputVector,
                                       vtkInformationVector* outputVector)
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->Initialize();
  mf::SingularNetwork network;
  mfvtk::SingularEdgeSummary summary;
  mf::SingularGraph graph;
  try {
    const mf::TetMesh mesh = mfvtk::toTetMesh(input);
    const mf::TetFrames frames = mf::decomposeFrames(mesh, framesOf(input, mesh));
    const std::vector<mf::FaceMatching> rows = faceMatchingsOf(input);
    const bool listed = input->GetFieldData()->GetArray("FaceMatchings") != nullptr;
    const mf::TetFaceMatchings matchings =
      listed ? mf::tetMatchingsFromList(mesh, rows) : mf::matchTetFrames(mesh, frames);
    this->UpdateProgress(0.3);
    const mf::TetSingularities edges =
      mf::extractTetSingularities(mesh, frames, matchings, this->AlignmentThreshold);
    summary = {edges.loopsTested, edges.edgeCounts, 0.0, edges.maxResidualAngle};
    network = mf::tetSingularNetwork(mesh, frames, edges);
    this->UpdateProgress(0.6);
    mf::SingularGraphOptions options;
    options.alignmentThreshold = this->AlignmentThreshold;
    options.smoothingIterations = this->SmoothingIterations;
    options.junctionCoreLength = this->JunctionCoreLength;
    graph = mf::buildSingularGraph(network, options);
  } catch (const mf::InputError& e) {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  mfvtk::fillSingularGraph(output, network, graph, this->OutputRawEdges);
  mfvtk::fillSingularGraphFieldData(output->GetFieldData(), summary, graph);
  return 1;
}

void vtkMFTetSingularities::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AlignmentThreshold: " << this->AlignmentThreshold << "\n"
     << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n"
     << indent << "JunctionCoreLength: " << this->JunctionCoreLength << "\n"
     << indent << "OutputRawEdges: " << this->OutputRawEdges << "\n";
}
