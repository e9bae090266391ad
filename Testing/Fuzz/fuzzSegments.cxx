// libFuzzer target: the segment-file reader of `walk` and `transport` (mfcli::readSegments) on
// arbitrary bytes. Either it throws mfcli::Failure, or every segment it returns is finite and
// there is at most one per line of the file.
#include "mfFuzzInput.h"

#include "mfcliError.h"
#include "mfcliSegmentFile.h"

#include <algorithm>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::vector<mfcli::Segment> segments;
  try {
    segments = mfcli::readSegments(mffuzz::writeInput(data, size, ".txt"));
  } catch (const mfcli::Failure&) {
    return 0;
  }
  const std::size_t lines = std::count(data, data + size, '\n') + 1;
  if (segments.size() > lines) {
    mffuzz::fail("more segments than lines");
  }
  for (const mfcli::Segment& s : segments) {
    if (!s.q.allFinite() || !s.p.allFinite()) {
      mffuzz::fail("non-finite segment accepted");
    }
  }
  return 0;
}
