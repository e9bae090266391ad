#ifndef mfcliSummary_h
#define mfcliSummary_h
// The pieces of the one-line summaries that several subcommands print (the frames, the singular
// curves, the voxel grid), so that `run` and the stage commands report a result in the same words.
#include <string>

class vtkDataObject;
class vtkImageData;
class vtkPolyData;

namespace mfcli {
/// "NX x NY x NZ".
std::string gridSize(vtkImageData* image);
/// Voxels with a non-zero point array `Mask` (0 without one).
long long insideVoxels(vtkImageData* image);
/// The first value of the field array `name` (Failure if the array is missing).
double fieldValue(vtkDataObject* data, const char* name);

/// "N x N x N voxels (M inside), I iterations (per level), final energy E[ (aborted)]".
std::string frameSummary(vtkImageData* frames);
/// "N singular curves (a valence 3, b valence 5, c other), total length L".
std::string curveSummary(vtkPolyData* curves);
/// curveSummary and ", largest matching residual R deg".
std::string singularitySummary(vtkPolyData* curves);
/// Per-tet fields: "E singular edges of length L, P % hugging the boundary (H), B boundary ends
/// per unit singular edge length" (the columns of a comparison with other tet-based tools).
std::string tetEdgeSummary(vtkPolyData* curves);
} // namespace mfcli

#endif
