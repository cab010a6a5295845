// Faults at the edges, through the real binary: a full disk (a file-size
// limit), an unwritable folder, ffmpeg dying mid-video, SIGINT and SIGTERM
// during a long render. Each: a clear error, a non-zero exit, no half file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_helpers.h"

namespace lksim {
namespace {

namespace fs = std::filesystem;
using test::Lksim;
using test::RunCommand;

bool EmptyDir(const std::string& d) { return fs::is_empty(d); }

TEST(Faults, DiskFullLeavesNoPartialFile) {
  const std::string dir = test::TempDir();
  std::string out;
  // ulimit -f 64: files over 64 KiB cannot grow; the CSV is about 2 MB.
  const int rc = RunCommand("bash -c 'ulimit -f 64; exec " + Lksim() + " run paper_case1_straight --csv " + dir +
                                "/a.csv --summary " + dir + "/a.json'", &out);
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("write failed"), std::string::npos) << out;
  EXPECT_TRUE(EmptyDir(dir)) << "a partial or temporary file was left";
}

TEST(Faults, UnwritableFolderIsAClearError) {
  std::string out;
  // /proc refuses new files even to root (a permission bit would not stop root).
  const int rc = RunCommand(Lksim() + " run paper_case1_straight --csv /proc/lksim_test/a.csv", &out);
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("/proc/lksim_test/a.csv"), std::string::npos) << out;
}

TEST(Faults, FfmpegDyingMidVideo) {
  const std::string dir = test::TempDir();
  fs::create_directories(dir + "/bin");
  // A stand-in ffmpeg that takes about 20 frames and dies.
  std::ofstream(dir + "/bin/ffmpeg") << "#!/bin/sh\nhead -c 1000000 > /dev/null\nexit 1\n";
  fs::permissions(dir + "/bin/ffmpeg", fs::perms::owner_all);
  std::string out;
  const int rc = RunCommand("PATH=" + dir + "/bin:$PATH " + Lksim() + " render --video " + dir +
                                "/out/v.mp4 --size 320x180", &out);
  EXPECT_EQ(rc, 1) << out;
  EXPECT_NE(out.find("ffmpeg"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(dir + "/out/v.mp4"));
  if (fs::exists(dir + "/out")) {
    EXPECT_TRUE(EmptyDir(dir + "/out")) << "temporary left";
  }
}

void ExpectStoppedBy(const char* signal_name, int code) {
  const std::string dir = test::TempDir();
  std::string out;
  const std::string cmd = "bash -c '" + Lksim() + " render --video " + dir + "/v.mp4 --size 640x360 2>" + dir +
                          "/err & pid=$!; sleep 2; kill -" + signal_name + " $pid; wait $pid; echo rc=$?'";
  ASSERT_EQ(RunCommand(cmd, &out), 0) << out;
  EXPECT_NE(out.find("rc=" + std::to_string(code)), std::string::npos) << out;
  const std::string err = test::ReadFile(dir + "/err");
  EXPECT_NE(err.find("no video written"), std::string::npos) << err;
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename(), "err") << "left behind: " << e.path();
}

TEST(Faults, SigtermDuringRenderRemovesThePartialVideo) { ExpectStoppedBy("TERM", 143); }
TEST(Faults, SigintDuringRenderRemovesThePartialVideo) { ExpectStoppedBy("INT", 130); }

}  // namespace
}  // namespace lksim
