// The frames image as the CLI writes it (frames.vti of `frames` and `run`). Header-only so that
// Benchmarks/benchIO times exactly what the CLI writes.
#ifndef mfcliFramesFile_h
#define mfcliFramesFile_h

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <algorithm>

namespace mfcli {
/// `frames` (a vtkMFFrameField output) with Frame and Rotation in single precision; every other
/// array is shared. With the filter's default compact storage they are float arrays already (and
/// SH too) and nothing is copied; `--double-precision` makes them double, and only the file gets
/// float32 Frame and Rotation (SH, which `export` resamples, stays double then). Both are
/// functions of the optimised field; as float32 they take a third less file, and every consumer
/// stays within its tolerances: the singular graph read back is the same graph, glyph and
/// streamline points move by < 1e-7 (docs/outputs.md).
inline vtkSmartPointer<vtkImageData> framesForFile(vtkImageData* frames)
{
  vtkNew<vtkImageData> copy;
  copy->ShallowCopy(frames);
  vtkPointData* pd = copy->GetPointData();
  for (const char* name : {"Frame", "Rotation"}) {
    auto* a = vtkDoubleArray::SafeDownCast(pd->GetArray(name));
    if (!a)
      continue;
    // A plain copy: vtkDataArray::DeepCopy across types goes through the generic tuple path and
    // took longer than writing the whole file (0.6 s for the 2 x 9 x 262144 values of depth 5).
    vtkNew<vtkFloatArray> single;
    single->SetName(name);
    single->SetNumberOfComponents(a->GetNumberOfComponents());
    single->SetNumberOfTuples(a->GetNumberOfTuples());
    const double* from = a->GetPointer(0);
    std::copy(from, from + a->GetNumberOfValues(), single->GetPointer(0));
    pd->RemoveArray(name);
    pd->AddArray(single);
  }
  pd->SetActiveScalars("Energy");
  vtkSmartPointer<vtkImageData> result = copy.Get();
  return result;
}
} // namespace mfcli

#endif
