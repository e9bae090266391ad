// BLAKE2b: the RFC 7693 test vector and digests from Python's hashlib.blake2b, whole and fed in
// pieces of every awkward size (block boundaries are where an incremental hash goes wrong).
#include "mfError.h"
#include "mfExpectInputError.h"
#include "mfHash.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <unistd.h>
#include <vector>

namespace {
std::vector<unsigned char> pattern(std::size_t n)
{
  std::vector<unsigned char> data(n);
  for (std::size_t i = 0; i < n; ++i) {
    data[i] = static_cast<unsigned char>(i % 251);
  }
  return data;
}
} // namespace

TEST(Hash, Rfc7693Abc)
{
  mf::Blake2b hash(64);
  hash.update("abc", 3);
  EXPECT_EQ(hash.hexDigest(),
            "ba80a53f981c4d0d6a2797b69f12f6e94c212f14685ac4b74b12bb6fdbffa2d1"
            "7d87c5392aab792dc252d5de4533cc9518d38aa8dbf1925ab92386edd4009923");
}

TEST(Hash, EmptyAndOneFullBlock)
{
  EXPECT_EQ(mf::Blake2b().hexDigest(),
            "0e5751c026e543b2e8ab2eb06099daa1d1e5df47778f7787faab45cdf12fe3a8");
  // Exactly one block: it must be compressed as the last one, not before the final call.
  const std::vector<unsigned char> zeros(128, 0);
  mf::Blake2b hash;
  hash.update(zeros.data(), zeros.size());
  EXPECT_EQ(hash.hexDigest(), "378d0caaaa3855f1b38693c1d6ef004fd118691c95c959d4efa950d6d6fcf7c1");
}

TEST(Hash, PiecesGiveTheDigestOfTheWhole)
{
  const std::vector<unsigned char> data = pattern(1000);
  const std::string expected = "b372d0608f720c8c3dd41e9c8eecb10143b41abe520b616607e754bf79c08331";
  for (std::size_t piece : {1, 7, 127, 128, 129, 1000}) {
    mf::Blake2b hash;
    for (std::size_t at = 0; at < data.size(); at += piece) {
      hash.update(data.data() + at, std::min(piece, data.size() - at));
    }
    EXPECT_EQ(hash.hexDigest(), expected) << "pieces of " << piece;
  }
}

TEST(Hash, FileDigestEqualsDataDigest)
{
  const std::string path =
    ::testing::TempDir() + "/mf-hash-" + std::to_string(static_cast<long>(getpid()));
  const std::vector<unsigned char> data = pattern(1000);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fwrite(data.data(), 1, data.size(), f);
  std::fclose(f);
  EXPECT_EQ(mf::hashFile(path), "b372d0608f720c8c3dd41e9c8eecb10143b41abe520b616607e754bf79c08331");
  std::remove(path.c_str());
  mftest::expectInputError([&] { mf::hashFile(path); }, {"cannot open", path});
}
