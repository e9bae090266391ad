// Atomic outputs: a failed or abandoned write leaves the old file byte for byte, no temporary is
// left behind, and an input of the process is never replaced. Write failures are injected with
// RLIMIT_FSIZE (write() then fails with EFBIG, as it fails with ENOSPC on a full disk), which needs
// no privileges.
#include "mfAtomicFile.h"
#include "mfError.h"
#include "mfExpectInputError.h"
#include "mfFrameFiles.h"
#include "mfMedit.h"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {
// A fresh folder per test and process (several build trees may run the tests at once).
class AtomicFileTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    Dir = ::testing::TempDir() + "/mf-atomic-" + std::to_string(static_cast<long>(getpid())) + "-" +
          ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(Dir);
    fs::create_directories(Dir);
  }
  void TearDown() override { fs::remove_all(Dir); }

  std::string path(const std::string& name) const { return Dir + "/" + name; }
  static std::string read(const std::string& p)
  {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static void put(const std::string& p, const std::string& text)
  {
    std::ofstream(p, std::ios::binary) << text;
  }
  // Names in the folder other than `keep`: the temporaries that should not be there.
  std::vector<std::string> others(const std::string& keep) const
  {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(Dir)) {
      if (e.path().filename() != keep) {
        names.push_back(e.path().filename().string());
      }
    }
    return names;
  }

  std::string Dir;
};

// Lowers the file size limit while it lives; writes past it fail with EFBIG.
class FileSizeLimit
{
public:
  explicit FileSizeLimit(rlim_t bytes)
  {
    std::signal(SIGXFSZ, SIG_IGN);
    getrlimit(RLIMIT_FSIZE, &Saved);
    rlimit lower = Saved;
    lower.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &lower);
  }
  ~FileSizeLimit() { setrlimit(RLIMIT_FSIZE, &Saved); }

private:
  rlimit Saved{};
};
} // namespace

TEST_F(AtomicFileTest, CommitReplacesTheFileAndLeavesNoTemporary)
{
  put(path("out.txt"), "old");
  {
    mf::AtomicFile file(path("out.txt"));
    EXPECT_EQ(read(path("out.txt")), "old"); // untouched until commit
    file.stream() << "new content";
    file.commit();
  }
  EXPECT_EQ(read(path("out.txt")), "new content");
  EXPECT_TRUE(others("out.txt").empty());
}

TEST_F(AtomicFileTest, AbandonedWriteKeepsTheOldFile)
{
  put(path("out.txt"), "old");
  {
    mf::AtomicFile file(path("out.txt"));
    std::fputs("half of it", file.file());
    EXPECT_TRUE(mf::isTemporaryName(fs::path(file.temporaryPath()).filename().string()));
  } // destroyed without commit, as when an exception unwinds the writer
  EXPECT_EQ(read(path("out.txt")), "old");
  EXPECT_TRUE(others("out.txt").empty());
}

TEST_F(AtomicFileTest, FailedStreamWriteKeepsTheOldFile)
{
  put(path("out.vti"), "old");
  const std::string big(1 << 20, 'x');
  {
    FileSizeLimit limit(64 * 1024);
    mf::AtomicFile file(path("out.vti"));
    file.stream() << big;
    EXPECT_TRUE(file.stream().good()); // the failure is held for commit, not shown to the writer
    mftest::expectInputError([&] { file.commit(); },
                             {"cannot write '" + path("out.vti") + "'", "File too large"});
  }
  EXPECT_EQ(read(path("out.vti")), "old");
  EXPECT_TRUE(others("out.vti").empty());
}

TEST_F(AtomicFileTest, FailedKernelWritersKeepTheOldFiles)
{
  put(path("out.fra"), "old fra");
  put(path("out.mesh"), "old mesh");
  std::vector<Eigen::Matrix3d> frames(20000, Eigen::Matrix3d::Identity() / 3.0);
  mf::MeditMesh mesh;
  mesh.vertices.assign(20000, Eigen::Vector3d(0.1, 0.2, 0.3));
  {
    FileSizeLimit limit(16 * 1024);
    mftest::expectInputError([&] { mf::writeFra(path("out.fra"), frames); }, {"out.fra"});
    mftest::expectInputError([&] { mf::writeMedit(path("out.mesh"), mesh); }, {"out.mesh"});
  }
  EXPECT_EQ(read(path("out.fra")), "old fra");
  EXPECT_EQ(read(path("out.mesh")), "old mesh");
  EXPECT_EQ(others("out.fra").size(), 1u); // out.mesh only
}

TEST_F(AtomicFileTest, ReplacedFileKeepsItsPermissions)
{
  put(path("out.txt"), "old");
  fs::permissions(path("out.txt"), fs::perms::owner_read | fs::perms::owner_write);
  mf::AtomicFile file(path("out.txt"));
  file.stream() << "new";
  file.commit();
  EXPECT_EQ(fs::status(path("out.txt")).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write);
}

TEST_F(AtomicFileTest, MissingFolderIsAClearError)
{
  mftest::expectInputError([&] { mf::AtomicFile file(path("no/such/out.txt")); },
                           {"cannot write '" + path("no/such/out.txt") + "'", "No such file"});
}

TEST_F(AtomicFileTest, ProtectedInputIsNeverReplaced)
{
  put(path("in.mesh"), "input");
  mf::protectInput(path("in.mesh"));
  mftest::expectInputError([&] { mf::AtomicFile file(path("in.mesh")); },
                           {"refusing to write", "in.mesh", "input"});
  // Through another name of the same file: compared by inode.
  fs::create_symlink(path("in.mesh"), path("link.mesh"));
  mftest::expectInputError([&] { mf::AtomicFile file(path("link.mesh")); }, {"link.mesh"});
  EXPECT_EQ(read(path("in.mesh")), "input");
  // A kernel writer refuses it too.
  mftest::expectInputError([&] { mf::writeMedit(path("in.mesh"), mf::MeditMesh{}); }, {"input"});
  EXPECT_EQ(read(path("in.mesh")), "input");
}

TEST_F(AtomicFileTest, RemoveTemporariesDeletesLiveTemporaries)
{
  put(path("out.txt"), "old");
  mf::AtomicFile file(path("out.txt"));
  file.stream() << "new";
  file.sync();
  ASSERT_TRUE(fs::exists(file.temporaryPath()));
  mf::removeTemporaries(); // what the CLI's SIGINT/SIGTERM handler calls
  EXPECT_FALSE(fs::exists(file.temporaryPath()));
  EXPECT_THROW(file.commit(), mf::InputError);
  EXPECT_EQ(read(path("out.txt")), "old");
}

TEST_F(AtomicFileTest, StaleTemporariesOfDeadProcessesAreRemoved)
{
  const pid_t child = fork();
  if (child == 0) {
    _exit(0);
  }
  waitpid(child, nullptr, 0); // a pid that no longer runs
  const std::string dead = ".frames.vti.mftmp-" + std::to_string(child) + "-0";
  const std::string mine = ".frames.vti.mftmp-" + std::to_string(getpid()) + "-99";
  put(path(dead), "x");
  put(path(mine), "x");
  put(path("frames.vti"), "x");
  EXPECT_TRUE(mf::isTemporaryName(dead));
  EXPECT_FALSE(mf::isTemporaryName("frames.vti"));
  EXPECT_FALSE(mf::isTemporaryName(".frames.vti.mftmp-12x-0"));
  EXPECT_EQ(mf::removeStaleTemporaries(Dir), 1);
  EXPECT_FALSE(fs::exists(path(dead)));
  EXPECT_TRUE(fs::exists(path(mine)));
  EXPECT_TRUE(fs::exists(path("frames.vti")));
}
