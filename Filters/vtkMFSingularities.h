/**
 * @class   vtkMFSingularities
 * @brief   the singular graph of a frame field, on a voxel grid or per tet on a tet mesh: the
 *          nodes and whole curves around which the frames do not match up
 *
 * Input port 0: the frames image of vtkMFFrameField (point data at the voxel centres):
 * `Rotation` (9, row-major R; the frame is F = A^-1 R), `Mask` (optional: all inside when
 * missing), and for curved metrics the transports `RotationXPlus`, `RotationYPlus`,
 * `RotationZPlus` (4, w x y z) and `MetricSqrt` (9) when vtkMFFrameField passes them through
 * (PassCoefficientArrays).
 * Input port 1 (optional, voxel field only; SetCoefficientsConnection / -Data): the coefficients
 * image of vtkMFRotationCoefficients on the same voxel grid; the transports (required there) and
 * MetricSqrt are then taken from it, so that a frames image without the coefficient arrays (as
 * `metricfields` writes frames.vti beside coefficients.vti) needs no copy of them.
 * Without transports on either port the grid is taken as flat (R_qp = I) and a warning is
 * issued; without MetricSqrt the classification uses A = I.
 *
 * Around every interior grid edge (a loop of 4 voxels a -> b -> c -> d -> a, all inside)
 * consecutive frames are matched after transport, G_ab = nearest octahedral element to
 * R_a^T R_ab^T R_b, and G_loop = G_ab G_bc G_cd G_da classifies the edge (MATH.md section 6,
 * SH-FACTS section 7, mfSingularities.h). The singular edges then form the singular graph
 * (mfSingularGraph.h): nodes where the number of singular edges is not 2, and whole curves
 * between them, each with ONE type (its quarter-turn edges classified against the curve's
 * smoothed tangent, so a line running diagonally through the grid keeps its valence), drawn at
 * sub-voxel accuracy (the staircase smoothed inside the voxels it touches).
 *
 * Input, per-tet field (a vtkUnstructuredGrid of VTK_TETRA cells, e.g. a .mesh plus a .fra as
 * `metricfields export` and other frame-field tools write them): the cell array `Frame` (9,
 * row-major F, columns = the tet's frame vectors; F = A^-1 R, split by its polar decomposition),
 * and optionally the field array `FaceMatchings` (integers, 5 components per row: tet a, tet b
 * and the signed axes p1 p2 p3 of a .perm row, vector i of a is sign(p_i) vector |p_i| of b;
 * faces not listed are the identity). Without FaceMatchings each face's matching is recomputed
 * from the frames (the nearest of the 24 rotations). Around every interior mesh edge the
 * matchings of its ring of tets compose to the loop element, classified as on the grid
 * (mfTetSingularities.h), and the singular mesh edges form the same graph; points are smoothed
 * within the mean length of the mesh edges at their vertex, JunctionCoreLength counts mean mesh
 * edge lengths, MaxHolonomyAngle is 0 (a per-tet field carries no transport).
 *
 * Output: vtkPolyData. Points: the nodes first (point i = node i), then the curves' inner points.
 * Cells: one vertex per node, then one polyline per curve (closed curves repeat their first
 * point); with OutputRawEdges, one line per singular dual edge instead of the curves.
 * Cell data (on every cell; -1 where it does not apply):
 *  - `CurveId` (int): the curve (for raw edges: the curve the edge belongs to); -1 on nodes;
 *  - `Valence` (int): 3 (index +1/4) or 5 (index -1/4), 0 for the other types;
 *  - `Type` (int): mf::SingularityType, 1 valence 3, 2 valence 5, 3 half turn (index +-1/2,
 *    valence 2 or 6), 5 other (holonomy that is not a quarter turn along the curve); raw edges
 *    carry their own loop's type, where 4 (misaligned) also occurs; -1 on nodes;
 *  - `Length` (double): geometric length (of the smoothed curve), `RawLength` (double): length
 *    of its dual edges (the staircase); 0 on nodes;
 *  - `Closed` (unsigned char): 1 for closed loops;
 *  - `NodeType` (int): mf::SingularNodeType, 0 junction, 1 boundary end, 2 interior end (a defect:
 *    a correct field has none); -1 on curves; `Degree` (int): curve ends at the node.
 * Field data: `NumberOfCurves`, `Valence3Curves`, `Valence5Curves`, `HalfTurnCurves`,
 * `OtherCurves`, `Junctions`, `BoundaryEnds`, `InteriorEnds`, `TotalLength` (geometric),
 * `TotalRawLength`, `Valence3Length`, `Valence5Length`, `SingularEdges` (6 components: edge counts
 * per loop type, index 0 unused), `LoopsTested`, `MaxHolonomyAngle`, `MaxResidualAngle` (radians;
 * residuals near 45 degrees mean the field is too coarse for the metric there); for a per-tet
 * field also `BoundaryHuggingEdges` (singular edges that touch the boundary or whose midpoint is
 * closer to it than their length) and `SingularEdgeLength` (their summed length).
 *
 * @sa mf::extractSingularities (mfSingularities.h), mf::extractTetSingularities and
 * mf::tetSingularNetwork (mfTetSingularities.h), mf::voxelSingularNetwork and
 * mf::buildSingularGraph (mfSingularGraph.h), the kernel functions this filter wraps
 */
#ifndef vtkMFSingularities_h
#define vtkMFSingularities_h

#include "MetricFieldsFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class vtkAlgorithmOutput;
class vtkDataObject;

class METRICFIELDSFILTERS_EXPORT vtkMFSingularities : public vtkPolyDataAlgorithm
{
public:
  static vtkMFSingularities* New();
  vtkTypeMacro(vtkMFSingularities, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The optional coefficients image (input port 1) holding the transports and MetricSqrt.
  void SetCoefficientsData(vtkDataObject* coefficients);
  void SetCoefficientsConnection(vtkAlgorithmOutput* output);
  ///@}

  ///@{
  /// A curve whose quarter turns have a rotation axis at |mean cos| < AlignmentThreshold with its
  /// tangent is typed other (5); a raw edge likewise against its own axis, misaligned (4).
  /// Default 0.5 (more than 60 degrees off).
  vtkSetClampMacro(AlignmentThreshold, double, 0.0, 1.0);
  vtkGetMacro(AlignmentThreshold, double);
  ///@}

  ///@{
  /// Taubin smoothing pairs for the curves' geometry (0: the raw staircase). Default 20.
  vtkSetClampMacro(SmoothingIterations, int, 0, 10000);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /// Junction cores up to this many voxels (tets: mean mesh-edge lengths) long are contracted
  /// into one junction (mf::SingularGraphOptions::junctionCoreLength). Default 2; 0 keeps them.
  vtkSetClampMacro(JunctionCoreLength, double, 0.0, 1000.0);
  vtkGetMacro(JunctionCoreLength, double);
  ///@}

  ///@{
  /// Output the singular edges (dual edges on the voxel-corner lattice, or mesh edges; one line
  /// each, with their own loop's type) instead of the curves, for debugging. Default off.
  vtkSetMacro(OutputRawEdges, bool);
  vtkGetMacro(OutputRawEdges, bool);
  vtkBooleanMacro(OutputRawEdges, bool);
  ///@}

protected:
  vtkMFSingularities();
  ~vtkMFSingularities() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double AlignmentThreshold = 0.5;
  int SmoothingIterations = 20;
  double JunctionCoreLength = 2.0;
  bool OutputRawEdges = false;

private:
  vtkMFSingularities(const vtkMFSingularities&) = delete;
  void operator=(const vtkMFSingularities&) = delete;
};

#endif
