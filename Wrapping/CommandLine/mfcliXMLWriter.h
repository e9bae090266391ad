// The one setting of every VTK XML file the CLI writes (and that Benchmarks/benchIO measures):
// inline binary (base64) data, LZ4-compressed, written to a stream the CLI owns (an
// mf::AtomicFile's, so that a file appears complete or not at all). Header-only so that the I/O
// benchmark times exactly what the CLI writes.
#ifndef mfcliXMLWriter_h
#define mfcliXMLWriter_h

#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"
#include "vtkXMLWriterBase.h"

#include <ostream>

namespace mfcli {
/// Sets `writer` to the CLI's XML output: inline binary data with `compressor` (default LZ4).
/// LZ4 rather than zlib: on a depth-5 frames.vti, LZ4 writes about 3x faster than zlib and reads
/// faster, for a file about 10 % larger (benchIO prints the numbers). The level (`level`, VTK's
/// 1-9; for LZ4 10 - acceleration) does not change the time: levels 1, 5 and 9 and no compressor
/// at all all take 0.77-0.79 s of CPU there (the base64 encoding dominates), level 9 is 2 % smaller
/// than 5. VTK's default 5 is kept until a level is measured on coefficients.vti too.
///
/// Inline binary rather than appended raw data: ParaView 5.11's VTK cannot read appended XML back
/// with Debian 12's patched expat (VTK issue 19258). This can go (appended raw data is smaller and
/// faster still) once a file written with SetDataModeToAppended() reads back through
/// vtkXMLImageDataReader linked against the system expat: benchIO's "appended" row tries exactly
/// that and prints whether the round trip worked.
constexpr int kXMLCompressionLevel = 5;
inline void configureXMLWriter(vtkXMLWriterBase* writer,
                               int compressor = vtkXMLWriterBase::LZ4,
                               int level = kXMLCompressionLevel)
{
  writer->SetDataModeToBinary();
  writer->SetCompressorType(compressor);
  writer->SetCompressionLevel(level);
}

/// A VTK XML writer that writes to a stream it is given. ParaView 5.11's vtkXMLWriter only keeps
/// such a stream in a protected member; writing through it rather than through a file name lets
/// the CLI write to its temporary file and keeps VTK away from its own error path for a failing
/// file (on a full disk the unstructured-grid writer frees its point arrays twice and crashes).
template<typename Base>
class StreamXMLWriter : public Base
{
public:
  static StreamXMLWriter* New()
  {
    auto* writer = new StreamXMLWriter;
    writer->InitializeObjectBase();
    return writer;
  }
  void SetOutputStream(std::ostream* stream) { this->Stream = stream; }
};

/// The XML writer for `data` (an image, unstructured grid or poly data; null for anything else),
/// configured as above and writing to `out`.
inline vtkSmartPointer<vtkXMLWriter> newXMLWriter(vtkDataObject* data, std::ostream& out)
{
  vtkSmartPointer<vtkXMLWriter> writer;
  auto use = [&](auto* typed) {
    typed->SetOutputStream(&out);
    writer.TakeReference(typed);
  };
  if (vtkImageData::SafeDownCast(data)) {
    use(StreamXMLWriter<vtkXMLImageDataWriter>::New());
  } else if (vtkUnstructuredGrid::SafeDownCast(data)) {
    use(StreamXMLWriter<vtkXMLUnstructuredGridWriter>::New());
  } else if (vtkPolyData::SafeDownCast(data)) {
    use(StreamXMLWriter<vtkXMLPolyDataWriter>::New());
  } else {
    return nullptr;
  }
  writer->SetInputDataObject(data);
  configureXMLWriter(writer);
  return writer;
}
} // namespace mfcli

#endif
