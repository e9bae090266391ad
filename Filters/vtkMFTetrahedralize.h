/**
 * @class   vtkMFTetrahedralize
 * @brief   quality tetrahedral mesh of a box or of a closed triangle surface (TetGen 1.5)
 *
 * With no input connection the filter meshes the axis-aligned box given by Bounds (default: the
 * unit cube). With a vtkPolyData on port 0 it meshes the volume enclosed by that closed surface
 * (polygons are used as facets; the surface must be closed and free of self-intersections).
 *
 * Output: a vtkUnstructuredGrid of positively oriented VTK_TETRA cells with double-precision
 * points. Parameters map to TetGen switches: RadiusEdgeRatio -> "q", MaxVolume -> "a".
 *
 * @sa tetrahedralize() of TetGen 1.5 (tetgen.h), the meshing kernel this filter wraps
 */
#ifndef vtkMFTetrahedralize_h
#define vtkMFTetrahedralize_h

#include "MetricFieldsFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class METRICFIELDSFILTERS_EXPORT vtkMFTetrahedralize : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMFTetrahedralize* New();
  vtkTypeMacro(vtkMFTetrahedralize, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Box meshed when no surface is connected: (xmin, xmax, ymin, ymax, zmin, zmax), VTK order.
  /// Default: the unit cube.
  vtkSetVector6Macro(Bounds, double);
  vtkGetVector6Macro(Bounds, double);
  ///@}

  ///@{
  /// Upper bound on the tet volume (TetGen "a"); <= 0 means no bound. Default 0.001.
  vtkSetMacro(MaxVolume, double);
  vtkGetMacro(MaxVolume, double);
  ///@}

  ///@{
  /// Bound on the radius-edge ratio of the tets (TetGen "q"); must be >= 1.1 for TetGen to
  /// terminate reliably; <= 0 disables quality refinement. Default 1.4.
  vtkSetMacro(RadiusEdgeRatio, double);
  vtkGetMacro(RadiusEdgeRatio, double);
  ///@}

protected:
  vtkMFTetrahedralize();
  ~vtkMFTetrahedralize() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Bounds[6] = {0.0, 1.0, 0.0, 1.0, 0.0, 1.0};
  double MaxVolume = 0.001;
  double RadiusEdgeRatio = 1.4;

private:
  vtkMFTetrahedralize(const vtkMFTetrahedralize&) = delete;
  void operator=(const vtkMFTetrahedralize&) = delete;
};

#endif
