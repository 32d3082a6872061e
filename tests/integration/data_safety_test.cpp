// No command loses a user's file: an output that is one of the inputs (by any name) is refused
// before anything is touched, a failed command leaves no partial file and an existing one as it
// was, and a write error is an input/output error naming the file.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/cli.hpp"
#include "support/streams.hpp"

namespace v3c {
namespace {

namespace fs = std::filesystem;
using test::RunResult;
using test::slurp;

// The bundled example: a V-DMC stream with every component, in the source tree.
fs::path example() { return fs::path(V3C_SOURCE_DIR) / "streams" / "example" / "example.v3c"; }

// Every command that writes a file, with its output given as OUT and its input as IN.
const std::vector<std::string> kWriters = {
    "parse IN -o OUT",
    "parse IN --format ndjson -o OUT",
    "parse IN --format text -o OUT",
    "parse IN --select '**.vuh_unit_type' -o OUT",
    "stats IN -o OUT",
    "stats IN --format json -o OUT",
    "stats IN --format csv -o OUT",
    "stats IN --format html -o OUT",
    "rewrite IN -o OUT",
    "extract IN --unit avd -o OUT",
    "diff IN IN -o OUT",
    "decode IN --video --no-png -o DIR --hashes OUT",
};

std::string fill(std::string command, const std::string& in, const std::string& out,
                 const std::string& dir) {
  const auto put = [&](const std::string& key, const std::string& value) {
    for (size_t at = command.find(key); at != std::string::npos; at = command.find(key, at))
      command.replace(at, key.size(), value), at += value.size();
  };
  put("IN", in);
  put("OUT", out);
  put("DIR", dir);
  return command;
}

class DataSafety : public test::CliTest {
 protected:
  fs::path copy_of_example(const std::string& name) {
    const fs::path p = dir_ / name;
    fs::copy_file(example(), p, fs::copy_options::overwrite_existing);
    return p;
  }
  // Files in the test directory that a command may have left behind (temporary files start
  // with a dot).
  std::vector<std::string> hidden_files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir_))
      if (e.path().filename().string().front() == '.') names.push_back(e.path().string());
    return names;
  }
};

TEST_F(DataSafety, TheExampleIsThere) {
  ASSERT_TRUE(fs::exists(example())) << example();
  // Every writer works on it, so the refusals below are refusals and not other failures.
  for (const std::string& command : kWriters) {
    const fs::path out = dir_ / "out";
    const RunResult r = run(fill(command, example().string(), out.string(), (dir_ / "d").string()));
    EXPECT_EQ(r.code, 0) << command << "\n" << r.err;
    EXPECT_TRUE(fs::exists(out)) << command;
    fs::remove(out);
  }
  EXPECT_TRUE(hidden_files().empty());
}

TEST_F(DataSafety, AnOutputThatIsAnInputIsRefusedByEveryName) {
  const std::string original = slurp(example());
  const fs::path in = copy_of_example("in.v3c");
  fs::create_symlink(in, dir_ / "symlink.v3c");
  fs::create_hard_link(in, dir_ / "hardlink.v3c");
  const std::vector<std::string> names = {in.string(), (dir_ / "symlink.v3c").string(),
                                          (dir_ / "hardlink.v3c").string(),
                                          (dir_ / "." / "in.v3c").string()};
  for (const std::string& command : kWriters) {
    for (const std::string& out : names) {
      const std::string line = fill(command, in.string(), out, (dir_ / "d").string());
      const RunResult r = run(line);
      EXPECT_EQ(r.code, 1) << line << "\n" << r.err;
      EXPECT_NE(r.err.find("is the input file"), std::string::npos) << line << "\n" << r.err;
      ASSERT_EQ(slurp(in), original) << line << " damaged its input";
    }
  }
  // The input named through the link, the output by its real name.
  const RunResult r = run("rewrite " + (dir_ / "symlink.v3c").string() + " -o " + in.string());
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(slurp(in), original);
  EXPECT_TRUE(fs::is_symlink(dir_ / "symlink.v3c"));
  EXPECT_FALSE(fs::exists(dir_ / "d")) << "decode made its directory before refusing";
  EXPECT_TRUE(hidden_files().empty());
}

TEST_F(DataSafety, StandardOutputOntoTheInputIsRefused) {
  const std::string original = slurp(example());
  const fs::path in = copy_of_example("in.v3c");
  for (const char* command :
       {"parse IN", "stats IN", "rewrite IN -o -", "extract IN --unit avd -o -"}) {
    const std::string cmd = std::string(V3C_CLI_PATH) + " " + fill(command, in.string(), "", "") +
                            " >> " + in.string() + " 2>/dev/null";
    const int status = std::system(cmd.c_str());
    EXPECT_EQ(WEXITSTATUS(status), 1) << cmd;
    ASSERT_EQ(slurp(in), original) << cmd;
  }
}

TEST_F(DataSafety, AFailedCommandLeavesNoFileAndAnOldOneAsItWas) {
  auto data = test::read_file(example());
  data.resize(data.size() * 2 / 3);  // inside a unit
  const fs::path cut = write_copy("cut.v3c", data);
  const fs::path zeros = write_copy("zeros.v3c", std::vector<uint8_t>(4096, 0));

  struct Case {
    std::string command;
    int code;
  };
  const std::vector<Case> cases = {
      {"rewrite " + cut.string() + " -o OUT", 3},
      {"rewrite " + zeros.string() + " -o OUT", 3},
      {"extract " + zeros.string() + " --unit avd -o OUT", 3},
      {"extract " + example().string() + " --unit ovd -o OUT", 3},  // no such unit
      {"stats " + example().string() + " --format xml -o OUT", 1},
      {"parse " + example().string() + " --depth deep -o OUT", 1},
  };
  for (const Case& c : cases) {
    const fs::path fresh = dir_ / "fresh.out";
    RunResult r = run(fill(c.command, "", fresh.string(), ""));
    EXPECT_EQ(r.code, c.code) << c.command << "\n" << r.err;
    EXPECT_FALSE(fs::exists(fresh)) << c.command << " left a file behind";

    const fs::path old = write_copy("old.out", {'o', 'l', 'd'});
    r = run(fill(c.command, "", old.string(), ""));
    EXPECT_EQ(r.code, c.code) << c.command;
    EXPECT_EQ(slurp(old), "old") << c.command << " touched the file it failed to replace";
  }
  // decode makes its directory only when it writes something.
  const RunResult r = run("decode " + zeros.string() + " --video -o " + (dir_ / "d").string());
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "d"));
  EXPECT_TRUE(hidden_files().empty());
}

TEST_F(DataSafety, AnOutputReplacedKeepsItsPermissionsAndItsLinks) {
  const fs::path real = write_copy("real.v3c", {'o', 'l', 'd'});
  ASSERT_EQ(::chmod(real.c_str(), 0640), 0);
  fs::create_symlink(real, dir_ / "link.v3c");
  const RunResult r = run("rewrite " + example().string() + " -o " + (dir_ / "link.v3c").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.v3c"));
  EXPECT_EQ(slurp(real), slurp(example()));
  struct stat st {};
  ASSERT_EQ(::stat(real.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);

  // A new file gets the permissions the umask gives.
  const RunResult n = run("rewrite " + example().string() + " -o " + (dir_ / "new.v3c").string());
  ASSERT_EQ(n.code, 0) << n.err;
  ASSERT_EQ(::stat((dir_ / "new.v3c").c_str(), &st), 0);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(st.st_mode & 07777, 0666u & ~mask);
}

// A writable file in a directory the user may not write to cannot be replaced by a rename: it is
// written in place. Run as the user nobody, for whom the permissions hold (root passes them).
TEST_F(DataSafety, AWritableFileInAReadOnlyDirectoryIsWrittenInPlace) {
  if (::geteuid() != 0 || std::system("command -v su > /dev/null && id nobody > /dev/null") != 0)
    GTEST_SKIP() << "needs root and su to run as nobody";
  const fs::path ro = dir_ / "ro";
  fs::create_directories(ro);
  const fs::path target = ro / "out.json";
  { std::ofstream(target) << "old"; }
  fs::permissions(target, fs::perms::all & ~fs::perms::others_exec & ~fs::perms::group_exec &
                              ~fs::perms::owner_exec);
  fs::permissions(ro, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                          fs::perms::others_read | fs::perms::others_exec);
  fs::permissions(dir_, fs::perms::others_exec, fs::perm_options::add);
  const fs::path example_copy = dir_ / "in.v3c";
  fs::copy_file(example(), example_copy);
  fs::permissions(example_copy, fs::perms::others_read, fs::perm_options::add);
  const std::string cmd = "su nobody -s /bin/sh -c '" + std::string(V3C_CLI_PATH) + " rewrite " +
                          example_copy.string() + " -o " + target.string() + "'";
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 0) << cmd;
  EXPECT_EQ(slurp(target), slurp(example()));
}

TEST_F(DataSafety, AWriteErrorIsAnInputOutputErrorNamingTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
  for (const std::string& command : kWriters) {
    const std::string line = fill(command, example().string(), "/dev/full", (dir_ / "d").string());
    const RunResult r = run(line);
    EXPECT_EQ(r.code, 2) << line << "\n" << r.err;
    EXPECT_NE(r.err.find("/dev/full"), std::string::npos) << line << "\n" << r.err;
  }
  // Standard output on a full device.
  for (const char* command : {"parse", "parse --format ndjson", "stats --format csv"}) {
    const std::string cmd = std::string(V3C_CLI_PATH) + " " + command + " " + example().string() +
                            " > /dev/full 2> " + (dir_ / "err").string();
    const int status = std::system(cmd.c_str());
    EXPECT_EQ(WEXITSTATUS(status), 2) << cmd;
    EXPECT_NE(slurp(dir_ / "err").find("standard output"), std::string::npos) << cmd;
  }
}

// A frame file that cannot be written (a directory has its name) makes the decode an
// input/output error naming it, whether files are written on worker threads or on the decoding
// one; the files written before it are whole and no temporary file is left.
TEST_F(DataSafety, AFrameFileThatCannotBeWrittenIsAnInputOutputError) {
  V3C_REQUIRE_STREAMS();
  const fs::path s1 = test::streams_dir() / "vdmc" / "s1_ai_gvd" / "s1_ai_gvd.vdmc";
  const fs::path whole = dir_ / "whole";
  ASSERT_EQ(run("decode " + s1.string() + " --frames 1 -o " + whole.string()).code, 0);
  for (const std::string threads : {"1", "0"}) {
    SCOPED_TRACE("--threads " + threads);
    const fs::path out = dir_ / ("threads" + threads);
    fs::create_directories(out / "s1_ai_gvd_0001_dec.png");
    const RunResult r =
        run("decode " + s1.string() + " -o " + out.string() + " --threads " + threads);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("s1_ai_gvd_0001_dec.png"), std::string::npos) << r.err;
    // Frame 0's files are those of a decode that fails nowhere (checked against the reference
    // decoder's in Cli.DecodeWritesTheReferenceDecodersMeshesAndTextures).
    for (const char* name :
         {"s1_ai_gvd_0000_dec.obj", "s1_ai_gvd_0000_dec.mtl", "s1_ai_gvd_0000_dec.png"})
      EXPECT_TRUE(slurp(out / name) == slurp(whole / name)) << name;
  }
  EXPECT_EQ(hidden_files(), std::vector<std::string>{});
}

}  // namespace
}  // namespace v3c
