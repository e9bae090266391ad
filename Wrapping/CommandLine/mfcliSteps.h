#ifndef mfcliSteps_h
#define mfcliSteps_h
// The pipeline steps that `run` shares with the stage subcommands (mesh, metric, coefficients,
// frames, singularities). Each step's options and the setup of its filter from them are defined
// once, beside the step's own subcommand (mfcli<Step>.cxx), and `run` calls the same functions,
// so that `run` and the stage commands compute the same field from the same options.
//
// A configure function only parses and validates (UsageError), so that `run` refuses a bad
// option before it meshes anything; the caller connects the inputs and runs mfcli::update.
#include "mfcli.h"
#include "mfcliProvenance.h"

#include "vtkAlgorithm.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkMFAdaptiveFrameField;
class vtkMFFrameField;
class vtkMFMetricDesign;
class vtkMFMetricField;
class vtkMFRotationCoefficients;
class vtkMFSingularities;
class vtkMFTetrahedralize;
class vtkPolyData;

namespace mfcli {
/// Runs a step's filter (its inputs set) with a progress bar labelled `stage` (mfcli::update),
/// stamps its output with the mesh it derives from (mfcliProvenance.h; nothing if `mesh` is
/// empty), writes it to `path` and returns it as a T (the filter keeps it alive).
template<typename T>
T* runStep(vtkAlgorithm* filter,
           const std::string& stage,
           const std::string& path,
           const MeshStamp& mesh = {})
{
  update(filter, stage);
  T* output = T::SafeDownCast(filter->GetOutputDataObject(0));
  stamp(output, mesh);
  write(output, path);
  return output;
}

// ---- mesh (mfcliMesh.cxx) --------------------------------------------------------------------
/// --box, --max-volume, --quality.
std::vector<Option> meshOptions();
/// The box (with --box: bounds, and by default tets of at most 1e-4 of its volume) and the
/// TetGen bounds. Without --box the caller sets the surface input.
void configureMesher(const Arguments& args, vtkMFTetrahedralize* mesher);

// ---- metric (mfcliMetric.cxx) ----------------------------------------------------------------
/// The source of A (--preset with --k, --matrix, --from-array, --size-field; --is-metric);
/// returns the words the summary uses for it ("preset layers2d (k = 10)").
std::string configureMetric(const Arguments& args, vtkMFMetricField* filter);

// ---- metric design (mfcliMetricDesign.cxx) ---------------------------------------------------
/// --design, --constraints, --boundary-size, --interior-size, --region-size,
/// --transition-length, --grading, --curvature.
std::vector<Option> metricDesignOptions();
/// Whether any design option is given (then the metric is designed, not assigned).
bool wantsMetricDesign(const Arguments& args);
/// Reads the constraints (the region from the .mesh at meshPath) and sets the filter up; returns
/// the words the summary uses ("harmonic design, 12 constraint points, boundary size 0.02").
std::string configureMetricDesign(const Arguments& args,
                                  const std::string& meshPath,
                                  vtkMFMetricDesign* filter);

// ---- coefficients (mfcliCoefficients.cxx) ------------------------------------------------------
/// --depth (default kDefaultDepth), --dimensions, --bounds, --eps, --scheme and the common
/// --threads.
void configureCoefficients(const Arguments& args, vtkMFRotationCoefficients* filter);

// ---- frames (mfcliFrames.cxx) ----------------------------------------------------------------
/// The frames step's options: the optimiser's (--steps, --tau-mult, --tau-exp, --refine-tau,
/// --tolerance, --single-level, --random-start), the boundary's (--feature-angle,
/// --boundary-voxels, --max-normal-blend), the precision, --max-memory and --all-arrays. All but
/// --steps and --max-normal-blend apply to the uniform grid only (`run --adaptive` refuses them).
std::vector<Option> frameOptions();
/// The optimiser options, --all-arrays (PassCoefficientArrays) and the common --threads.
void configureFrames(const Arguments& args, vtkMFFrameField* filter);

// ---- singularities (mfcliSingularities.cxx) ----------------------------------------------------
/// --alignment, --smoothing, --junction-core, --raw-edges (not --coefficients: `run` connects
/// its own).
std::vector<Option> singularityOptions();
void configureSingularities(const Arguments& args, vtkMFSingularities* filter);

// ---- adaptive frames (mfcliAdaptive.cxx) -------------------------------------------------------
/// --adaptive and the refinement criteria: --interior-depth, --boundary-depth, --boundary-band,
/// --metric-depth, --metric-threshold, --singular-depth, --singular-band, --resample-depth.
std::vector<Option> adaptiveOptions();
/// --depth (the finest, 0..12), the criteria, --eps, --scheme, --steps, --max-memory and
/// --threads.
void configureAdaptive(const Arguments& args, vtkMFAdaptiveFrameField* filter);
} // namespace mfcli

#endif
