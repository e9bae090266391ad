#ifndef vtkMFArrays_h
#define vtkMFArrays_h
// Internal (not wrapped): reading the named point arrays of an image into the kernel's types and
// writing the filters' one-value field arrays, shared by the filters so that every array is
// checked, and every problem worded, the same way.
#include "mfVoxelGrid.h"

#include <vector>

class vtkDataArray;
class vtkFieldData;
class vtkImageData;

namespace mfvtk {
/// The voxel grid of an image's points (dims, the position of its first point, spacing). Throws
/// mf::InputError "the <imageKind> image is empty" for an image without points.
mf::VoxelGrid voxelGridOf(vtkImageData* image, const char* imageKind);

/// The point array `name` of `image`, checked to have `components` components and one tuple per
/// point (mf::InputError otherwise). A missing array is nullptr when `expectedFrom` is null
/// (an optional array), else an mf::InputError naming the filter the image should come from.
vtkDataArray* imagePointArray(vtkImageData* image,
                              const char* name,
                              int components,
                              const char* imageKind,
                              const char* expectedFrom);

/// The values of `array` as doubles for a kernel that reads them in place: its own memory when it
/// is a double array (no copy: the per-voxel coefficient arrays are the largest inputs), else
/// `copy`, filled with its values. Valid while the array (or `copy`) lives.
const double* doubleValues(vtkDataArray* array, std::vector<double>& copy);

/// Adds the one-tuple field array `name` = value (`array`: an empty array of the wanted type).
void addFieldValue(vtkFieldData* fieldData, vtkDataArray* array, const char* name, double value);

/// Adds the field string array ConnectionScheme = mf::connectionSchemeName(scheme): the scheme the
/// transports were computed with, which `export --perm` uses again for the face matchings.
void addConnectionScheme(vtkFieldData* fieldData, int scheme);
} // namespace mfvtk

#endif
