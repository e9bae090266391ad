#include "vtkMFArrays.h"

#include "mfConnection.h"
#include "mfError.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

#include <sstream>
#include <string>

namespace mfvtk {
mf::VoxelGrid voxelGridOf(vtkImageData* image, const char* imageKind)
{
  if (image->GetNumberOfPoints() == 0) {
    throw mf::InputError(std::string("the ") + imageKind + " image is empty");
  }
  int dims[3], extent[6];
  double origin[3], spacing[3];
  image->GetDimensions(dims);
  image->GetExtent(extent);
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  mf::VoxelGrid grid;
  for (int a = 0; a < 3; ++a) {
    grid.dims[a] = dims[a];
    // The origin is the position of index (0, 0, 0); a sub-extent starts elsewhere.
    grid.origin[a] = origin[a] + extent[2 * a] * spacing[a];
    grid.spacing[a] = spacing[a];
  }
  return grid;
}

vtkDataArray* imagePointArray(vtkImageData* image,
                              const char* name,
                              int components,
                              const char* imageKind,
                              const char* expectedFrom)
{
  vtkDataArray* a = image->GetPointData()->GetArray(name);
  if (!a) {
    if (expectedFrom) {
      throw mf::InputError(std::string("the ") + imageKind + " image has no point array '" + name +
                           "' (expected the output of " + expectedFrom + ")");
    }
    return nullptr;
  }
  if (a->GetNumberOfComponents() != components ||
      a->GetNumberOfTuples() != image->GetNumberOfPoints()) {
    std::ostringstream msg;
    msg << "the point array '" << name << "' has " << a->GetNumberOfComponents()
        << " components and " << a->GetNumberOfTuples() << " tuples; expected " << components
        << " and " << image->GetNumberOfPoints();
    throw mf::InputError(msg.str());
  }
  return a;
}

const double* doubleValues(vtkDataArray* array, std::vector<double>& copy)
{
  if (vtkDoubleArray* d = vtkDoubleArray::SafeDownCast(array))
    return d->GetPointer(0);
  const vtkIdType n = array->GetNumberOfValues();
  copy.resize(static_cast<std::size_t>(n));
  const int comps = array->GetNumberOfComponents();
  for (vtkIdType i = 0; i < n; ++i)
    copy[static_cast<std::size_t>(i)] = array->GetComponent(i / comps, static_cast<int>(i % comps));
  return copy.data();
}

void addFieldValue(vtkFieldData* fieldData, vtkDataArray* array, const char* name, double value)
{
  array->SetName(name);
  array->SetNumberOfTuples(1);
  array->SetTuple1(0, value);
  fieldData->AddArray(array);
}

void addConnectionScheme(vtkFieldData* fieldData, int scheme)
{
  vtkNew<vtkStringArray> name;
  name->SetName("ConnectionScheme");
  name->InsertNextValue(mf::connectionSchemeName(static_cast<mf::ConnectionScheme>(scheme)));
  fieldData->AddArray(name);
}
} // namespace mfvtk
