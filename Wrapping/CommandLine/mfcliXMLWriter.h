// The one setting of every VTK XML file the CLI writes (and that Benchmarks/benchIO measures):
// inline binary (base64) data, LZ4-compressed. Header-only so that the I/O benchmark times
// exactly what the CLI writes.
#ifndef mfcliXMLWriter_h
#define mfcliXMLWriter_h

#include "vtkXMLWriterBase.h"

namespace mfcli {
/// Sets `writer` to the CLI's XML output: inline binary data with `compressor` (default LZ4).
/// LZ4 rather than zlib: on a depth-5 frames.vti, LZ4 writes about 8x faster than zlib and reads
/// faster, for a file about 10 % larger (benchIO prints the numbers).
///
/// Inline binary rather than appended raw data: ParaView 5.11's VTK cannot read appended XML back
/// with Debian 12's patched expat (VTK issue 19258). This can go (appended raw data is smaller and
/// faster still) once a file written with SetDataModeToAppended() reads back through
/// vtkXMLImageDataReader linked against the system expat: benchIO's "appended" row tries exactly
/// that and prints whether the round trip worked.
inline void configureXMLWriter(vtkXMLWriterBase* writer, int compressor = vtkXMLWriterBase::LZ4)
{
  writer->SetDataModeToBinary();
  writer->SetCompressorType(compressor);
}
} // namespace mfcli

#endif
