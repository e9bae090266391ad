#include "mfScenes.h"

#include "vtkMFFrameGlyphs.h"
#include "vtkMFFrameStreamlines.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCutter.h"
#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkOutlineFilter.h"
#include "vtkPNGWriter.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTubeFilter.h"
#include "vtkUnstructuredGrid.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>

namespace mfscenes {
void addOutline(vtkRenderer* renderer, vtkDataSet* data)
{
  vtkNew<vtkOutlineFilter> outline;
  outline->SetInputData(data);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(outline->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.2, 0.2, 0.2);
  actor->GetProperty()->SetLineWidth(2.0);
  renderer->AddActor(actor);
}

void addMetricSlice(vtkRenderer* renderer, vtkUnstructuredGrid* mesh, int axis, int component)
{
  double bounds[6];
  mesh->GetBounds(bounds);
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]));
  double normal[3] = {0, 0, 0};
  normal[axis] = 1.0;
  plane->SetNormal(normal);
  vtkNew<vtkCutter> cutter;
  cutter->SetInputData(mesh);
  cutter->SetCutFunction(plane);
  cutter->Update();
  vtkDataArray* metric = cutter->GetOutput()->GetPointData()->GetArray("MetricSqrt");
  double range[2] = {0.0, 1.0};
  if (metric) {
    metric->GetRange(range, component);
  }
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.667, 0.0);
  lut->SetVectorModeToComponent();
  lut->SetVectorComponent(component);
  lut->SetTableRange(range[0], range[1] > range[0] ? range[1] : range[0] + 1.0);
  lut->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cutter->GetOutputPort());
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("MetricSqrt");
  mapper->SetLookupTable(lut);
  mapper->UseLookupTableScalarRangeOn();
  mapper->ScalarVisibilityOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  addOutline(renderer, mesh);
}

void addFrameGlyphs(vtkRenderer* renderer, vtkImageData* frames, int stride)
{
  vtkNew<vtkMFFrameGlyphs> glyphs;
  glyphs->SetInputData(frames);
  glyphs->SetStride(stride);
  vtkNew<vtkLookupTable> lut;
  lut->SetNumberOfTableValues(3);
  lut->SetTableValue(0, 0.85, 0.25, 0.2);
  lut->SetTableValue(1, 0.3, 0.7, 0.3);
  lut->SetTableValue(2, 0.25, 0.4, 0.85);
  lut->SetTableRange(0, 2);
  lut->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(glyphs->GetOutputPort());
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("FrameAxis");
  mapper->SetColorModeToMapScalars(); // unsigned char would otherwise be taken as colours
  mapper->SetLookupTable(lut);
  mapper->UseLookupTableScalarRangeOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
  addOutline(renderer, frames);
}

void addStreamlines(vtkRenderer* renderer, vtkImageData* frames, int direction, int seedStride)
{
  vtkNew<vtkMFFrameStreamlines> lines;
  lines->SetInputData(frames);
  lines->SetDirection(direction);
  lines->SetSeedStride(seedStride);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(lines->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.1, 0.3, 0.6);
  actor->GetProperty()->SetLineWidth(1.5);
  renderer->AddActor(actor);
  addOutline(renderer, frames);
}

void addSingularityTubes(vtkRenderer* renderer, vtkPolyData* singularities, double radius)
{
  vtkNew<vtkTubeFilter> tubes;
  tubes->SetInputData(singularities);
  tubes->SetRadius(radius);
  tubes->SetNumberOfSides(12);
  tubes->CappingOn();
  vtkNew<vtkLookupTable> lut;
  // Valence 3 red, 4 (unused) grey, 5 blue, everything else (types >= 6 or 0) yellow.
  lut->SetNumberOfTableValues(7);
  for (int v = 0; v < 7; ++v) {
    lut->SetTableValue(v, 0.95, 0.8, 0.1);
  }
  lut->SetTableValue(3, 0.85, 0.15, 0.15);
  lut->SetTableValue(4, 0.6, 0.6, 0.6);
  lut->SetTableValue(5, 0.15, 0.3, 0.85);
  lut->SetTableRange(0, 6);
  lut->Build();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(tubes->GetOutputPort());
  mapper->SetScalarModeToUseCellFieldData();
  mapper->SelectColorArray("Valence");
  mapper->SetLookupTable(lut);
  mapper->UseLookupTableScalarRangeOn();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);
}

vtkSmartPointer<vtkRenderWindow> makeWindow(vtkRenderer* renderer, int width, int height)
{
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->ResetCamera();
  vtkCamera* camera = renderer->GetActiveCamera();
  double focal[3];
  camera->GetFocalPoint(focal);
  const double distance = camera->GetDistance();
  const double dir[3] = {1.0, -1.6, 0.9};
  const double n = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
  camera->SetPosition(focal[0] + distance * dir[0] / n,
                      focal[1] + distance * dir[1] / n,
                      focal[2] + distance * dir[2] / n);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();
  camera->Zoom(1.05);
  return window;
}

void writePNG(vtkRenderWindow* window, const std::string& path)
{
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();
}
} // namespace mfscenes
