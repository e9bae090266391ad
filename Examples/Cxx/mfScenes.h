#ifndef mfScenes_h
#define mfScenes_h
// The scenes of the examples (and of the rendered-image regression tests, which render exactly
// these): the pictures people expect from frame-field papers. Each function adds actors to a
// renderer; cameras and colours are fixed so that images are reproducible.
#include "vtkSmartPointer.h"

#include <string>

class vtkDataSet;
class vtkImageData;
class vtkPolyData;
class vtkRenderer;
class vtkRenderWindow;
class vtkUnstructuredGrid;

namespace mfscenes {
/// A wireframe box around the domain (bounds of `data`).
void addOutline(vtkRenderer* renderer, vtkDataSet* data);

/// The plane through the mesh's centre with normal `axis` (0, 1, 2), coloured by one component
/// (0..8, row-major) of the point array `MetricSqrt`.
void addMetricSlice(vtkRenderer* renderer,
                    vtkUnstructuredGrid* meshWithMetric,
                    int axis,
                    int component);

/// Frame glyphs (vtkMFFrameGlyphs) of every `stride`-th voxel, faces coloured by frame axis.
void addFrameGlyphs(vtkRenderer* renderer, vtkImageData* frames, int stride);

/// Streamlines of frame direction `direction` (vtkMFFrameStreamlines), seeded every
/// `seedStride` voxels.
void addStreamlines(vtkRenderer* renderer, vtkImageData* frames, int direction, int seedStride);

/// The singularity graph as tubes coloured by `Valence` (3 red, 5 blue, other yellow).
void addSingularityTubes(vtkRenderer* renderer, vtkPolyData* singularities, double radius);

/// An offscreen render window of the given size holding `renderer`, with a fixed camera looking
/// at the renderer's visible props from direction (1, -1.6, 0.9) (elevation and azimuth fixed).
vtkSmartPointer<vtkRenderWindow> makeWindow(vtkRenderer* renderer, int width, int height);

/// Renders and writes a PNG.
void writePNG(vtkRenderWindow* window, const std::string& path);
} // namespace mfscenes

#endif
