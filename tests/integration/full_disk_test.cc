// A disk that fills up mid-run: train exits 3 naming ENOSPC, the last checkpoint stands,
// summary.json says "failed" (the space reserved at the start makes room for it), and the
// resume command is printed. On a small tmpfs in a mount namespace of the test's own, so
// nothing outlives the test; Skipped with the reason where the machine does not allow it.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sched.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "harness.h"

namespace cgnp::testing {
namespace {

using std::chrono::seconds;

// Writes into `path` until the file system is full; returns the errno that stopped it.
int Fill(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) return errno;
  const std::vector<char> chunk(64 * 1024, 'x');
  int error = 0;
  while (error == 0)
    if (::write(fd, chunk.data(), chunk.size()) < 0) error = errno;
  ::close(fd);
  return error;
}

TEST(FullDiskTest, ExitsThreeNamingEnospcKeepsTheCheckpointAndSaysHowToResume) {
  // A mount namespace of this process's own (its children share it): the tmpfs goes with it.
  if (::unshare(CLONE_NEWNS) != 0) GTEST_SKIP() << "no mount namespace: " << std::strerror(errno);
  if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0)
    GTEST_SKIP() << "cannot make mounts private: " << std::strerror(errno);
  TempDir dir;
  const std::string disk = dir / "disk";
  std::filesystem::create_directories(disk);
  if (::mount("tmpfs", disk.c_str(), "tmpfs", 0, "size=4m") != 0)
    GTEST_SKIP() << "cannot mount a 4 MiB tmpfs: " << std::strerror(errno);
  struct Unmount {
    std::string path;
    ~Unmount() { ::umount2(path.c_str(), MNT_DETACH); }   // before the folder goes
  } unmount{disk};

  // Long enough (200 generations) to be running when the disk fills.
  const std::string config = WriteConfig(dir, "full", 1, "reassign_bound_s: 1", 200);
  const std::string out = disk + "/out";
  Process train({CoordinatorBinary(), "train", "--config", config, "--out", out, "--in-process", "--threads", "1"},
                dir / "train.log");
  ASSERT_TRUE(WaitFor([&] { return GenerationsDone(out) >= 1; }, seconds(60))) << ReadText(dir / "train.log");
  EXPECT_EQ(Fill(disk + "/filler"), ENOSPC);

  ASSERT_EQ(train.Wait(seconds(60)), 3) << ReadText(dir / "train.log");
  const std::string log = ReadText(dir / "train.log");
  EXPECT_NE(log.find("No space left on device (ENOSPC)"), std::string::npos) << log;
  EXPECT_NE(log.find("--out " + out + " --resume"), std::string::npos) << log;
  EXPECT_GE(GenerationsDone(out), 1) << "the last checkpoint stands";
  const nlohmann::json summary = Summary(out);
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_NE(summary["message"].get<std::string>().find("ENOSPC"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out + "/.cgnp-reserve"));
}

}  // namespace
}  // namespace cgnp::testing
