/**
 * @class   vtkMFTetSingularities
 * @brief   singular graph of a per-tet frame field on a tet mesh (a .mesh plus a .fra, as
 *          `metricfields export` and other frame-field tools write them)
 *
 * Input: a vtkUnstructuredGrid of VTK_TETRA cells with the cell array `Frame` (9, row-major F,
 * columns = the tet's three frame vectors; F = A^-1 R, split by its polar decomposition, so a
 * frame in a metric is read correctly), and optionally the field array `FaceMatchings` (integer,
 * 5 components per row: tet a, tet b, and the signed axes p1 p2 p3 of a .perm row: vector i of a
 * is sign(p_i) vector |p_i| of b; faces not listed are the identity). Without FaceMatchings each
 * face's matching is recomputed from the frames (the nearest of the 24 rotations).
 *
 * Around every interior edge of the mesh the matchings of its ring of tets compose to the loop
 * element, classified like the voxel loops of vtkMFSingularities (mfTetSingularities.h); the
 * singular edges are chained into the same singular graph (mfSingularGraph.h): nodes (junction,
 * boundary end on the mesh boundary, interior end) and whole curves with one type, smoothed
 * within a ball of the mean mesh-edge length around each vertex.
 *
 * Output: exactly the cells, cell arrays and field arrays of vtkMFSingularities (see there);
 * MaxHolonomyAngle is 0 (a per-tet field carries no transport) and MaxResidualAngle is the
 * largest angle between a tet's matched frame and its neighbour's.
 *
 * @sa mf::extractTetSingularities, mf::tetSingularNetwork (mfTetSingularities.h) and
 * mf::buildSingularGraph (mfSingularGraph.h), the kernel functions this filter wraps
 */
#ifndef vtkMFTetSingularities_h
#define vtkMFTetSingularities_h

#include "MetricFieldsFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class METRICFIELDSFILTERS_EXPORT vtkMFTetSingularities : public vtkPolyDataAlgorithm
{
public:
  static vtkMFTetSingularities* New();
  vtkTypeMacro(vtkMFTetSingularities, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// As vtkMFSingularities::AlignmentThreshold. Default 0.5.
  vtkSetClampMacro(AlignmentThreshold, double, 0.0, 1.0);
  vtkGetMacro(AlignmentThreshold, double);
  ///@}

  ///@{
  /// Taubin smoothing pairs for the curves' geometry (0: the raw chain of mesh edges). Default
  /// 20.
  vtkSetClampMacro(SmoothingIterations, int, 0, 10000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /// Junction cores up to this many mean mesh-edge lengths are contracted into one junction
  /// (mf::SingularGraphOptions::junctionCoreLength). Default 2; 0 keeps them as curves.
  vtkSetClampMacro(JunctionCoreLength, double, 0.0, 1000.0);
  vtkGetMacro(JunctionCoreLength, double);
  ///@}

  ///@{
  /// Output the singular mesh edges (one line each, with their own loop's type) instead of the
  /// curves, for debugging. Default off.
  vtkSetMacro(OutputRawEdges, bool);
  vtkGetMacro(OutputRawEdges, bool);
  vtkBooleanMacro(OutputRawEdges, bool);
  ///@}

protected:
  vtkMFTetSingularities() = default;
  ~vtkMFTetSingularities() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double AlignmentThreshold = 0.5;
  int SmoothingIterations = 20;
  double JunctionCoreLength = 2.0;
  bool OutputRawEdges = false;

private:
  vtkMFTetSingularities(const vtkMFTetSingularities&) = delete;
  void operator=(const vtkMFTetSingularities&) = delete;
};

#endif
