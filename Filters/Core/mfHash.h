#ifndef mfHash_h
#define mfHash_h
// Content hashes for run manifests and provenance stamps: BLAKE2b (RFC 7693), chosen because it is
// fast in portable C++ and checkable with standard tools (`b2sum -l 256 FILE`, Python's
// hashlib.blake2b(digest_size=32)).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

namespace mf {
/// Incremental, unkeyed BLAKE2b with a digest of 1 to 64 bytes.
class Blake2b
{
public:
  explicit Blake2b(int digestBytes = 32);
  void update(const void* data, std::size_t size);
  /// Finishes the hash and returns the digest as lower-case hex (2 * digestBytes characters).
  /// The object is spent afterwards.
  std::string hexDigest();

private:
  void compress(const unsigned char* block, bool last);

  std::array<std::uint64_t, 8> H;
  std::array<unsigned char, 128> Buffer{};
  std::size_t Filled = 0;
  std::uint64_t Counter[2] = {0, 0};
  int DigestBytes;
};

/// BLAKE2b-256 of a file's bytes as hex. Throws mf::InputError if it cannot be read.
std::string hashFile(const std::string& path);
} // namespace mf

#endif
