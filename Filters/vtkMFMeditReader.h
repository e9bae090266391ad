/**
 * @class   vtkMFMeditReader
 * @brief   reads the tetrahedra of a Medit .mesh file
 *
 * Output: a vtkUnstructuredGrid of VTK_TETRA cells with double-precision points, in file order,
 * and the integer cell array `MeditReference` (the reference number the file gives each tet).
 * Tet orientation is kept as in the file (Medit files commonly contain negatively oriented tets;
 * MetricFields' filters accept both orientations).
 *
 * @sa mf::readMedit (mfMedit.h), the kernel's reader this filter wraps
 */
#ifndef vtkMFMeditReader_h
#define vtkMFMeditReader_h

#include "MetricFieldsFiltersModule.h"
#include "vtkUnstructuredGridAlgorithm.h"

class METRICFIELDSFILTERS_EXPORT vtkMFMeditReader : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkMFMeditReader* New();
  vtkTypeMacro(vtkMFMeditReader, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The .mesh file to read.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

protected:
  vtkMFMeditReader();
  ~vtkMFMeditReader() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkMFMeditReader(const vtkMFMeditReader&) = delete;
  void operator=(const vtkMFMeditReader&) = delete;
};

#endif
