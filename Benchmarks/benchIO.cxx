// Benchmark (not a test): the write and read time and the size of a frames image (frames.vti of
// `metricfields run`) for each XML writer setting, so that the I/O share of a run stays visible.
// It builds the frames image once through the pipeline (metric preset layers2d k = 10, rotation
// coefficients, vtkMFFrameField with up to --steps steps per level; as the CLI writes it: without
// the coefficient arrays, Frame and Rotation float32, mfcliFramesFile.h), then per setting writes
// it with vtkXMLImageDataWriter and reads it back with vtkXMLImageDataReader:
//   zlib, lz4, none   inline binary (base64), as the CLI writes (mfcliXMLWriter.h; lz4 is its
//                     choice), with that compressor at compression level 1 (fastest), 5 (VTK's
//                     default) or 9;
//   appended lz4      appended raw data: whether it reads back with the system expat (VTK issue
//                     19258) decides whether the CLI may leave inline binary.
//
//   benchIO [--mesh FILE.mesh] [--depths D D] [--steps N] [--threads N] [--repeat R] [--out DIR]
//
// Default mesh Testing/Data/cubeM.mesh, depth 5 (64^3 voxels), 300 steps, best of --repeat 1,
// files in --out /tmp (removed afterwards). Prints one line per setting with wall and CPU times
// (on a loaded shared machine the wall time measures the other jobs too); never fails on timing.
#include "benchCommon.h"
#include "mfcliFramesFile.h"
#include "mfcliXMLWriter.h"

#include "vtkMFFrameField.h"
#include "vtkMFMetricField.h"
#include "vtkMFRotationCoefficients.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace {
int usage()
{
  std::fprintf(stderr,
               "usage: benchIO [--mesh FILE.mesh] [--depths D D] [--steps N] [--threads N] "
               "[--repeat R] [--out DIR]\n");
  return 2;
}

struct Setting
{
  const char* name;
  int compressor;
  int level; ///< vtkXMLWriterBase::SetCompressionLevel, 1 (fastest) to 9; for LZ4 10 - acceleration
  bool appended;
};

// The frames image of the pipeline at `depth` (coarse to fine, up to `steps` steps per level).
vtkSmartPointer<vtkImageData> framesImage(vtkUnstructuredGrid* mesh,
                                          int depth,
                                          int steps,
                                          const bench::CommonOptions& common)
{
  vtkNew<vtkMFMetricField> metric;
  metric->SetInputData(mesh);
  metric->SetSourceToPreset();
  metric->SetPreset(vtkMFMetricField::PRESET_LAYERS_2D);
  metric->SetK(10);
  vtkNew<vtkMFRotationCoefficients> coefficients;
  coefficients->SetInputConnection(metric->GetOutputPort());
  coefficients->SetDepth(depth);
  coefficients->SetScheme(common.scheme);
  bench::applyThreads(coefficients.Get(), common.threads);
  vtkNew<vtkMFFrameField> frames;
  frames->SetInputConnection(coefficients->GetOutputPort());
  frames->SetBoundaryMeshConnection(metric->GetOutputPort());
  frames->SetMaximumIterations(steps);
  frames->PassCoefficientArraysOff(); // coefficients.vti holds them
  bench::applyThreads(frames.Get(), common.threads);
  frames->Update();
  if (frames->GetErrorCode() != 0)
    return nullptr;
  return mfcli::framesForFile(frames->GetOutput());
}
} // namespace

int main(int argc, char** argv)
{
  bench::CommonOptions common(5, 5);
  int steps = 300, repeat = 1;
  std::string out = "/tmp";
  const bool parsed = common.parse(argc, argv, [&](const std::string& a, bench::Arguments& args) {
    const char* v = nullptr;
    if (a == "--steps" && (v = args.next()))
      steps = std::atoi(v);
    else if (a == "--repeat" && (v = args.next()))
      repeat = std::atoi(v);
    else if (a == "--out" && (v = args.next()))
      out = v;
    else
      return false;
    return true;
  });
  if (!parsed || common.firstDepth < 0 || common.firstDepth > 8 || steps < 1 || repeat < 1)
    return usage();
  const int threadCount = bench::setUpThreads(common.threads);
  vtkSmartPointer<vtkUnstructuredGrid> mesh = bench::readMesh(common.mesh);
  if (!mesh)
    return 1;
  const int depth = common.firstDepth;
  const auto t0 = std::chrono::steady_clock::now();
  vtkSmartPointer<vtkImageData> image = framesImage(mesh, depth, steps, common);
  if (!image) {
    std::printf("depth %d: the pipeline failed\n", depth);
    return 1;
  }
  std::printf("frames image at depth %d: %lld voxels, %d point arrays, %.0f MiB in memory, "
              "computed in %.2f s (%d threads)\n",
              depth,
              static_cast<long long>(image->GetNumberOfPoints()),
              image->GetPointData()->GetNumberOfArrays(),
              image->GetActualMemorySize() / 1024.0,
              bench::seconds(t0),
              threadCount);

  const int cli = mfcli::kXMLCompressionLevel;
  const Setting settings[] = {{"zlib 5", vtkXMLWriterBase::ZLIB, 5, false},
                              {"zlib 1", vtkXMLWriterBase::ZLIB, 1, false},
                              {"lz4 9", vtkXMLWriterBase::LZ4, 9, false},
                              {"lz4 5", vtkXMLWriterBase::LZ4, 5, false},
                              {"lz4 1", vtkXMLWriterBase::LZ4, 1, false},
                              {"none", vtkXMLWriterBase::NONE, cli, false},
                              {"appended lz4", vtkXMLWriterBase::LZ4, cli, true}};
  const std::string path = out + "/benchIO-frames.vti";
  for (const Setting& s : settings) {
    double write = 1e300, read = 1e300, writeCpu = 1e300, readCpu = 1e300;
    bool roundTrip = true;
    for (int r = 0; r < repeat; ++r) {
      vtkNew<vtkXMLImageDataWriter> writer;
      writer->SetInputData(image);
      writer->SetFileName(path.c_str());
      mfcli::configureXMLWriter(writer, s.compressor, s.level);
      if (s.appended)
        writer->SetDataModeToAppended();
      auto t = std::chrono::steady_clock::now();
      double c = bench::cpuSeconds();
      const int wrote = writer->Write();
      write = std::min(write, bench::seconds(t));
      writeCpu = std::min(writeCpu, bench::cpuSeconds() - c);

      vtkNew<vtkXMLImageDataReader> reader;
      reader->SetFileName(path.c_str());
      t = std::chrono::steady_clock::now();
      c = bench::cpuSeconds();
      reader->Update();
      read = std::min(read, bench::seconds(t));
      readCpu = std::min(readCpu, bench::cpuSeconds() - c);
      vtkImageData* back = reader->GetOutput();
      roundTrip =
        roundTrip && wrote && reader->GetErrorCode() == 0 &&
        back->GetNumberOfPoints() == image->GetNumberOfPoints() &&
        back->GetPointData()->GetNumberOfArrays() == image->GetPointData()->GetNumberOfArrays();
    }
    std::error_code ec;
    const double mb = std::filesystem::file_size(path, ec) / 1e6;
    std::printf("%-13s write %.3f s (cpu %.3f s), read %.3f s (cpu %.3f s), size %.1f MB, round "
                "trip %s\n",
                s.name,
                write,
                writeCpu,
                read,
                readCpu,
                ec ? -1.0 : mb,
                roundTrip ? "ok" : "FAILED");
    std::fflush(stdout);
  }
  std::filesystem::remove(path);
  return 0;
}
