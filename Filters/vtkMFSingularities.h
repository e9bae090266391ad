/**
 * @class   vtkMFSingularities
 * @brief   singular curves of a voxel frame field: polylines along the grid edges around which
 *          the frames do not match up
 *
 * Input: the frames image of vtkMFFrameField (point data at the voxel centres): `Rotation` (9,
 * row-major R; the frame is F = A^-1 R), `Mask` (optional: all inside when missing), and for
 * curved metrics the transports `RotationXPlus`, `RotationYPlus`, `RotationZPlus` (4, w x y z)
 * and `MetricSqrt` (9) that vtkMFFrameField passes through. Without the transports the grid is
 * taken as flat (R_qp = I) and a warning is issued; without MetricSqrt the classification uses
 * A = I.
 *
 * Around every interior grid edge (a loop of 4 voxels a -> b -> c -> d -> a, all inside)
 * consecutive frames are matched after transport, G_ab = nearest octahedral element to
 * R_a^T R_ab^T R_b, and G_loop = G_ab G_bc G_cd G_da classifies the edge (MATH.md section 6,
 * SH-FACTS section 7, mfSingularities.h). Singular edges are chained into polylines of one type.
 *
 * Output: vtkPolyData, one polyline per singular curve (points on the voxel-corner lattice).
 * Cell data:
 *  - `Valence` (int): 3 (index +1/4) or 5 (index -1/4) for edge singularities; 0 for the other
 *    types, see `Type`;
 *  - `Type` (int): mf::SingularityType, 1 valence 3, 2 valence 5, 3 half turn (index +-1/2,
 *    valence 2 or 6), 4 misaligned (quarter turn about an axis not along the edge), 5 other
 *    (120-degree loop, not an edge singularity);
 *  - `Length` (double): the curve's length;
 *  - `Closed` (unsigned char): 1 for closed loops.
 * Field data: `NumberOfCurves`, `Valence3Curves`, `Valence5Curves`, `OtherCurves`,
 * `SingularEdges` (6 components: edge counts per Type, index 0 unused), `TotalLength`,
 * `LoopsTested`, `MaxHolonomyAngle`, `MaxResidualAngle` (radians; residuals near 45 degrees mean
 * the field is too coarse for the metric there).
 *
 * @sa mf::extractSingularities (mfSingularities.h), the kernel this filter wraps
 */
#ifndef vtkMFSingularities_h
#define vtkMFSingularities_h

#include "MetricFieldsFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class METRICFIELDSFILTERS_EXPORT vtkMFSingularities : public vtkPolyDataAlgorithm
{
public:
  static vtkMFSingularities* New();
  vtkTypeMacro(vtkMFSingularities, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// A quarter-turn loop whose rotation axis makes |cos| < AlignmentThreshold with the edge is
  /// "misaligned" (Type 4) instead of valence 3 or 5. Default 0.5 (more than 60 degrees off).
  vtkSetClampMacro(AlignmentThreshold, double, 0.0, 1.0);
  vtkGetMacro(AlignmentThreshold, double);
  ///@}

protected:
  vtkMFSingularities() = default;
  ~vtkMFSingularities() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double AlignmentThreshold = 0.5;

private:
  vtkMFSingularities(const vtkMFSingularities&) = delete;
  void operator=(const vtkMFSingularities&) = delete;
};

#endif
