/**
 * @class   vtkMFFrameField
 * @brief   octahedral frame field in a metric on a voxel grid (MBO, Palmer, Bommes, Solomon 2020)
 *
 * Input port 0, either
 *  - the coefficients image of vtkMFRotationCoefficients (point data at the voxel centres:
 *    `RotationXPlus`, `RotationYPlus`, `RotationZPlus` (4 components w, x, y, z), `Mask`,
 *    `MetricSqrt` (9, row-major A = g^(1/2)) and optionally `PairValid` (3)), or
 *  - a tetrahedral mesh (vtkUnstructuredGrid) with the point array `MetricSqrt`: the filter then
 *    runs vtkMFRotationCoefficients internally at Depth with CoefficientScheme (its default
 *    settings otherwise).
 * Input port 1 (optional): the tetrahedral mesh of the domain, whose boundary faces give the
 * boundary normals when port 0 is an image. Without a mesh (image input and nothing on port 1)
 * the normals are the axis directions in which a boundary voxel's neighbour is missing: exact for
 * a box, a staircase for curved domains.
 *
 * Optimisation (mfFrameOptimizer.h): frames are degree-4 spherical-harmonic 9-vectors; each
 * iteration is one backward-Euler heat step of the connection Laplacian (neighbours transported
 * by D(R_qp); Jacobi-preconditioned CG, warm-started) followed by the projection onto the
 * octahedral variety (warm-started Newton) and, on boundary voxels, onto the frames with one axis
 * along A^-1 n (one frame vector g-orthogonal to the boundary). Coarse to fine over grid levels.
 *
 * Output: vtkImageData on the same voxel grid, point data
 *  - `Frame` (9, row-major F = A^-1 R: its columns are the g-orthonormal frame vectors; zero where
 *    masked), `Rotation` (9, row-major R; identity where masked), `SH` (9, D(R) x_ref; the
 *    three are float arrays with SinglePrecision, the default),
 *    `Energy` (local energy: half the energy of the voxel's edges, so that it sums to the total),
 *    `Mask`, `Constraint` (unsigned char: 0 masked, 1 interior, 2 aligned with one boundary
 *    normal, 3 fixed by two boundary normals at edges and corners),
 *  - with PassCoefficientArrays (default on), the input's coefficient arrays passed through
 *    (`RotationXPlus` ..., `PairValid`, `MetricSqrt`), so that vtkMFSingularities can run on the
 *    output alone. In memory this shares the arrays (no copy); it matters for a written file,
 *    which then repeats the coefficients image (`metricfields` writes them once, in
 *    coefficients.vti, and gives vtkMFSingularities that image on its second input).
 * Output port 1 (vtkPolyData): the sharp features of the boundary mesh that fix frames
 * (mf::classifyFeatureEdges, docs/sharp-features.md): one line per feature edge of the surface
 * and one vertex per feature corner, cell data `FeatureKind` (unsigned char: 1 convex edge,
 * 2 concave edge, 5 corner) and `Dihedral` (interior dihedral angle in degrees; 0 for corners);
 * field data `ConvexEdges`, `ConcaveEdges`, `Corners`, `FeatureAngle`, `RoundingWidth`. Empty
 * without a mesh.
 *
 * Field data: `Iterations` (total over all levels), `EnergyHistory` (energy after every iteration,
 * coarse levels first), `FinalEnergy`, `LevelDimensions` (3 per level), `LevelIterations`,
 * `LevelCGIterations`, `LevelSeconds` (wall time per level), `LevelHeatSeconds` and
 * `LevelProjectionSeconds` (of which in the heat steps and in the projections),
 * `LevelHeatCPUSeconds`, `LevelProjectionCPUSeconds` (the process's CPU seconds there, all
 * threads), `LevelSettledProjections` (interior voxel projections whose start already met the warm
 * projection's acceptance test, mf::FrameOptimizerOptions::projectionSkip),
 * `LevelColdProjections` (warm starts that fell back to the seeded projection), `Aborted`, with a
 * mesh `FeatureAngle` and `RoundingWidth` (what `metricfields export` classifies the tets' features
 * with), plus the input image's field data.
 *
 * Multi-threaded through vtkMFThreads.h (UseAllCores, ThreadNumber), reports
 * progress, abortable (the output is then the field reached so far, `Aborted` = 1).
 *
 * Bad input (missing or malformed coefficient arrays, NaN in the coefficients or the metric, an
 * all-masked domain, invalid parameters, a grid whose memory estimate exceeds MaximumMemory) is
 * reported with an error naming the problem before anything large is allocated, and RequestData
 * returns 0.
 *
 * The defaults are the kernel's (mf::FrameOptimizerOptions, mf::kDefaultConnectionScheme),
 * except SinglePrecision (on here, off in the kernel).
 *
 * @sa mf::optimizeFrameField (mfFrameOptimizer.h), the kernel this filter wraps;
 *     vtkMFRotationCoefficients, run internally for a mesh input
 */
#ifndef vtkMFFrameField_h
#define vtkMFFrameField_h

#include "MetricFieldsFiltersModule.h"
#include "vtkImageAlgorithm.h"
#include "vtkMFConnection.h" // for the SchemeType values of CoefficientScheme

class vtkAlgorithmOutput;
class vtkDataObject;
class vtkPolyData;

class METRICFIELDSFILTERS_EXPORT vtkMFFrameField : public vtkImageAlgorithm
{
public:
  static vtkMFFrameField* New();
  vtkTypeMacro(vtkMFFrameField, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The values of mf::InitialField (checked at compile time in the .cxx).
  enum InitialFieldType
  {
    INITIAL_IDENTITY = 0, ///< R = I projected onto the boundary constraints (deterministic)
    INITIAL_RANDOM = 1    ///< uniformly random rotations from Seed
  };

  ///@{
  /// The optional mesh for the boundary normals (input port 1).
  void SetBoundaryMeshData(vtkDataObject* mesh);
  void SetBoundaryMeshConnection(vtkAlgorithmOutput* output);
  ///@}

  ///@{
  /// Grid depth d when port 0 is a mesh: 2^(d+1) voxels along the longest side of its bounding
  /// box, cubic voxels (vtkMFRotationCoefficients). Default 4. Values outside [0, 10] are refused.
  vtkSetMacro(Depth, int);
  vtkGetMacro(Depth, int);
  ///@}

  ///@{
  /// Mesh input: the edge length of the cubic voxels; > 0 overrides Depth. Default 0.
  vtkSetMacro(VoxelSize, double);
  vtkGetMacro(VoxelSize, double);
  ///@}

  ///@{
  /// Mesh input: 2^(Depth+1) voxels along every axis, stretched to the box. Default off.
  vtkSetMacro(StretchedVoxels, bool);
  vtkGetMacro(StretchedVoxels, bool);
  vtkBooleanMacro(StretchedVoxels, bool);
  ///@}

  ///@{
  /// Connection scheme of the internal vtkMFRotationCoefficients (mesh input), a
  /// vtkMFConnection::SchemeType (the values of mf::ConnectionScheme). Default RECOVERED
  /// (mf::kDefaultConnectionScheme): the thesis scheme's per-tet constant curl makes W jump
  /// between the tets a voxel segment crosses, and on a TetGen box mesh of the 2D-analogue layers
  /// the transports that should vanish scatter by tenths of a radian; the field then breaks into
  /// many short singular pieces.
  vtkSetClampMacro(CoefficientScheme,
                   int,
                   vtkMFConnection::THESIS,
                   vtkMFConnection::PIECEWISE_CONSTANT);
  vtkGetMacro(CoefficientScheme, int);
  void SetCoefficientSchemeToThesis() { this->SetCoefficientScheme(vtkMFConnection::THESIS); }
  void SetCoefficientSchemeToRecovered() { this->SetCoefficientScheme(vtkMFConnection::RECOVERED); }
  void SetCoefficientSchemeToCentroid() { this->SetCoefficientScheme(vtkMFConnection::CENTROID); }
  void SetCoefficientSchemeToPiecewiseConstant()
  {
    this->SetCoefficientScheme(vtkMFConnection::PIECEWISE_CONSTANT);
  }
  /// The old name of SetCoefficientSchemeToCentroid.
  void SetCoefficientSchemeToConstantMetric()
  {
    this->SetCoefficientScheme(vtkMFConnection::CENTROID);
  }
  ///@}

  ///@{
  /// CellMetric of the internal vtkMFRotationCoefficients (a
  /// vtkMFRotationCoefficients::CellMetricType: 0 the mean of the vertex values, 1 their edge
  /// lengths; used by PIECEWISE_CONSTANT only). Default 0.
  vtkSetMacro(CoefficientCellMetric, int);
  vtkGetMacro(CoefficientCellMetric, int);
  ///@}

  ///@{
  /// Sharp features of the boundary mesh (mf::FeatureEdgeOptions::featureAngle): an edge whose
  /// faces' normals are at least FeatureAngle degrees apart (and not folded beyond 135) is a
  /// convex or concave feature edge and fixes the frames of the voxels it crosses. Default 45
  /// (the dihedral rounded to the nearest multiple of 90). Values outside [1, 89] are refused.
  vtkSetMacro(FeatureAngle, double);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /// Roundings narrower than this (world units, mf::FeatureEdgeOptions::roundingWidth) count as
  /// sharp: a boundary voxel whose surface within the box of this side about its centre turns by
  /// FeatureAngle or more, with no sharp feature in its own box, gets the frame best aligned with
  /// all of that surface's normals, so a fillet narrower than this is meshed as the edge it rounds
  /// and forces no singular curve along it (docs/sharp-features.md, "Roundings taken as sharp").
  /// Default 0 (off: every rounding is resolved, and a rounded convex edge carries a curve).
  /// Negative or non-finite values are refused.
  vtkSetMacro(RoundingWidth, double);
  vtkGetMacro(RoundingWidth, double);
  ///@}

  ///@{
  /// With a boundary mesh (mf::BoundaryVoxelOptions): which voxels are boundary voxels
  /// (BOUNDARY_CROSSING, the default: those the surface crosses; BOUNDARY_NEIGHBOUR: those with a
  /// masked neighbour, for comparison), and MaximumNormalBlend: off the sharp features a boundary
  /// voxel takes the area-weighted mean normal of the surface inside it where that is at most this
  /// many degrees from the normal of the triangle nearest to its centre, else that triangle's
  /// normal (default 10; 0: always the nearest triangle's, 90: always the mean; values outside
  /// [0, 90] are refused). docs/sharp-features.md measures both.
  enum BoundaryVoxelsValues
  {
    BOUNDARY_CROSSING = 0,
    BOUNDARY_NEIGHBOUR = 1
  };
  vtkSetClampMacro(BoundaryVoxels, int, BOUNDARY_CROSSING, BOUNDARY_NEIGHBOUR);
  vtkGetMacro(BoundaryVoxels, int);
  vtkSetMacro(MaximumNormalBlend, double);
  vtkGetMacro(MaximumNormalBlend, double);
  ///@}

  /// The feature edges and corners (output port 1).
  vtkPolyData* GetFeatureEdges();

  ///@{
  /// Diffusion steps (MBO iterations) per grid level, at most. Default 300.
  vtkSetClampMacro(MaximumIterations, int, 1, 1000000);
  vtkGetMacro(MaximumIterations, int);
  ///@}

  ///@{
  /// Step schedule of the coarsest level tau_s = TauMultiplier / (lambda_1 s^TauExponent)
  /// (Palmer et al.'s modified MBO: 50 and 3); finer levels RefineTau / s^TauExponent in grid
  /// units (default 4).
  vtkSetClampMacro(TauMultiplier, double, 1e-12, 1e12);
  vtkGetMacro(TauMultiplier, double);
  vtkSetClampMacro(TauExponent, double, 0.0, 100.0);
  vtkGetMacro(TauExponent, double);
  vtkSetClampMacro(RefineTau, double, 1e-12, 1e12);
  vtkGetMacro(RefineTau, double);
  ///@}

  ///@{
  /// Early stop of a level when the relative energy change or the relative field change of an
  /// iteration is below this. Default 1e-4 (see mfFrameOptimizer.h for the measurement).
  vtkSetClampMacro(RelativeTolerance, double, 0.0, 1.0);
  vtkGetMacro(RelativeTolerance, double);
  ///@}

  ///@{
  /// CG of each heat step: iteration cap (default 20) and residual reduction (default 1e-2).
  vtkSetClampMacro(CGMaximumIterations, int, 1, 100000);
  vtkGetMacro(CGMaximumIterations, int);
  vtkSetClampMacro(CGTolerance, double, 0.0, 1.0);
  vtkGetMacro(CGTolerance, double);
  ///@}

  ///@{
  /// Transports with |vec q| <= IdentityTransportTolerance are applied as the identity (default 0:
  /// only exact ones; 1e-14 skips the round-off identities of the segment walk and about halves
  /// the optimisation time; mf::FrameOptimizerOptions::identityTolerance).
  vtkSetClampMacro(IdentityTransportTolerance, double, 0.0, 1e-6);
  vtkGetMacro(IdentityTransportTolerance, double);
  ///@}

  ///@{
  /// Compact storage (default on; off = the kernel's double arithmetic throughout,
  /// mf::FrameOptimizerOptions::singlePrecision): the optimiser stores its work vectors and
  /// rotations as floats (computing in double, but for the neighbours' transports D(R) v, in
  /// float lanes), and the output's `Frame`, `Rotation` and `SH`
  /// are float arrays (SH is then the float work vector itself; Frame and Rotation are written
  /// as float by metricfields anyway), which takes the peak memory of a depth-6 run from about
  /// 540 to under 400 bytes per voxel (docs/memory.md). The field differs beyond its last bits
  /// from the double one: the same singular graph and energy within 0.1 % on the thesis
  /// experiments at depths 4-6.
  vtkSetMacro(SinglePrecision, bool);
  vtkGetMacro(SinglePrecision, bool);
  vtkBooleanMacro(SinglePrecision, bool);
  ///@}

  ///@{
  /// Coarse to fine (default on): coarsen by 2 while every dimension is even and at least
  /// 2 * CoarsestSize (default 8) and the coarse loop holonomy is at most MaximumCoarseHolonomy
  /// radians (default pi: no limit).
  vtkSetMacro(CoarseToFine, bool);
  vtkGetMacro(CoarseToFine, bool);
  vtkBooleanMacro(CoarseToFine, bool);
  vtkSetClampMacro(CoarsestSize, int, 1, 1 << 20);
  vtkGetMacro(CoarsestSize, int);
  vtkSetClampMacro(MaximumCoarseHolonomy, double, 0.0, 3.14159265358979323846);
  vtkGetMacro(MaximumCoarseHolonomy, double);
  ///@}

  ///@{
  /// Starting field of the coarsest level. Default INITIAL_IDENTITY.
  vtkSetClampMacro(InitialField, int, INITIAL_IDENTITY, INITIAL_RANDOM);
  vtkGetMacro(InitialField, int);
  vtkSetMacro(Seed, int);
  vtkGetMacro(Seed, int);
  ///@}

  ///@{
  /// Refuse grids whose estimated memory (coefficients, optimiser, output) exceeds this many
  /// MiB. 0 (default): three quarters of the machine's physical memory.
  vtkSetClampMacro(MaximumMemory, double, 0.0, 1e12);
  vtkGetMacro(MaximumMemory, double);
  ///@}

  ///@{
  /// Threads (vtkMFThreads.h): all cores (default), or ThreadNumber when UseAllCores is off. The
  /// frames do not depend on the thread count. The process-wide vtkSMPTools state is not changed.
  vtkSetMacro(UseAllCores, bool);
  vtkGetMacro(UseAllCores, bool);
  vtkBooleanMacro(UseAllCores, bool);
  vtkSetClampMacro(ThreadNumber, int, 1, 1024);
  vtkGetMacro(ThreadNumber, int);
  ///@}

  ///@{
  /// Pass the input's coefficient arrays (`RotationXPlus`, `RotationYPlus`, `RotationZPlus`,
  /// `PairValid`, `MetricSqrt`) to the output. Default on.
  vtkSetMacro(PassCoefficientArrays, bool);
  vtkGetMacro(PassCoefficientArrays, bool);
  vtkBooleanMacro(PassCoefficientArrays, bool);
  ///@}

  /// Estimated peak memory in MiB for a grid of `voxels` voxels, with (`withCoefficients`) or
  /// without computing the coefficients here, with compact (single-precision) storage or in
  /// double.
  static double EstimateMemory(double voxels, bool withCoefficients, bool singlePrecision);

protected:
  vtkMFFrameField();
  ~vtkMFFrameField() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Depth = 4;
  double VoxelSize = 0.0;
  bool StretchedVoxels = false;
  double FeatureAngle;
  double RoundingWidth;
  int BoundaryVoxels = BOUNDARY_CROSSING;
  double MaximumNormalBlend;
  // The constructor sets these from the kernel's defaults.
  int CoefficientScheme;
  int CoefficientCellMetric = 0;
  int MaximumIterations;
  double TauMultiplier;
  double TauExponent;
  double RefineTau;
  double RelativeTolerance;
  int CGMaximumIterations;
  double CGTolerance;
  double IdentityTransportTolerance;
  bool SinglePrecision = true;
  bool CoarseToFine;
  int CoarsestSize;
  double MaximumCoarseHolonomy;
  int InitialField;
  int Seed;
  double MaximumMemory = 0.0;
  bool PassCoefficientArrays = true;
  bool UseAllCores = true;
  int ThreadNumber = 1;

private:
  vtkMFFrameField(const vtkMFFrameField&) = delete;
  void operator=(const vtkMFFrameField&) = delete;
};

#endif
