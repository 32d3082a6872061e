// The malformed-stream corpus: each case of tests/malformed/cases.json is a real stream with one
// declared corruption, applied here, and the exact outcome the v3c command must give: exit code,
// error message and structure path, diagnostic codes, and the byte and bit, derived from the
// corruption and the stream layout this test finds itself (tests/malformed/layout.hpp). Every
// run is also checked not to crash, hang or use more memory than such small inputs justify.
// See docs/malformed.md.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <csignal>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include "malformed/corrupt.hpp"
#include "malformed/layout.hpp"
#include "support/cli.hpp"
#include "support/sanitizer.hpp"
#include "support/streams.hpp"

namespace v3c {
namespace {

namespace fs = std::filesystem;
using malformed::Json;

// Peak resident memory allowed for one run on these inputs (tens of kilobytes): a stream can make
// the tool allocate no more than it can justify. ASan's shadow memory needs more.
constexpr long kMaxRssKiB = test::kSanitized ? 512 * 1024 : 64 * 1024;
constexpr unsigned kTimeoutSeconds = 30;

struct CliRun {
  int code = -1;   // exit code, or -1 when killed by a signal
  int signal = 0;  // the signal that ended it
  long max_rss_kib = 0;
  std::string out, err;
};

// `v3c ARGS` in a child process of its own: its peak memory from wait4, an alarm against hangs,
// and (without ASan, which reserves terabytes of address space) a cap on its address space so
// that an oversized allocation fails at once instead of succeeding on a large machine.
CliRun run_cli(const std::vector<std::string>& args, const fs::path& dir) {
  const fs::path out = dir / "stdout", err = dir / "stderr";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    if (!test::kSanitized) {
      const rlimit as{rlim_t{2} << 30, rlim_t{2} << 30};
      ::setrlimit(RLIMIT_AS, &as);
    }
    ::alarm(kTimeoutSeconds);
    std::vector<char*> argv{const_cast<char*>(V3C_CLI_PATH)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(V3C_CLI_PATH, argv.data());
    ::_exit(127);
  }
  CliRun r;
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  if (WIFEXITED(status)) r.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.max_rss_kib = usage.ru_maxrss;
  r.out = test::slurp(out);
  r.err = test::slurp(err);
  return r;
}

struct Case {
  std::string name;
  Json spec;
};

// What gtest prints for a case: its name, not the bytes of the struct.
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::vector<Case> load_cases() {
  std::ifstream in(V3C_MALFORMED_CASES);
  const Json all = Json::parse(in, nullptr, true, true);
  std::vector<Case> cases;
  for (const Json& c : all.at("cases")) cases.push_back({c.at("name"), c});
  return cases;
}

bool is_bundled(const std::string& stream) { return stream.rfind("example/", 0) == 0; }

fs::path stream_path(const std::string& stream) {
  if (is_bundled(stream)) return fs::path(V3C_SOURCE_DIR) / "streams" / stream;
  return test::streams_dir() / stream;
}

class Malformed : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("v3c_malformed_" + GetParam().name + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun run(std::vector<std::string> args) const {
    CliRun r = run_cli(args, dir_);
    std::string line;
    for (const auto& a : args) line += " " + a;
    EXPECT_EQ(r.signal, 0) << "v3c" << line << " was killed by signal " << r.signal
                           << (r.signal == SIGALRM ? " (hang)" : "") << "\n"
                           << r.err;
    EXPECT_LE(r.max_rss_kib, kMaxRssKiB)
        << "v3c" << line << " peaked at " << r.max_rss_kib << " KiB";
    return r;
  }

  // The JSON of `v3c parse` on the unmodified stream, once per stream.
  const Json& pristine(const std::string& stream, const fs::path& file) const {
    static std::map<std::string, Json> cache;
    auto it = cache.find(stream);
    if (it == cache.end()) {
      const CliRun r = run({"parse", file.string()});
      it = cache.emplace(stream, Json::parse(r.out)).first;
    }
    return it->second;
  }

  fs::path dir_;
};

std::string where(uint64_t bit) {
  return "byte " + std::to_string(bit / 8) + " bit " + std::to_string(bit % 8);
}

const malformed::StreamLayout& layout_for(const Json& anchor, const malformed::StreamLayout& before,
                                          const malformed::StreamLayout& after) {
  return anchor.value("in", "original") == "corrupted" ? after : before;
}

void check_error(const Json& want, const Json& doc, const CliRun& r,
                 const malformed::StreamLayout& before, const malformed::StreamLayout& after) {
  const Json* got = nullptr;
  if (want.at("scope") == "fatal") {
    ASSERT_TRUE(doc.contains("error")) << "no fatal error in the JSON";
    got = &doc.at("error");
  } else {
    const auto k = want.at("unit").get<size_t>();
    ASSERT_LT(k, doc.at("units").size()) << "the JSON lost the unit with the error";
    ASSERT_TRUE(doc.at("units")[k].contains("error")) << "units[" << k << "] has no error";
    got = &doc.at("units")[k].at("error");
  }
  const uint64_t bit =
      malformed::resolve_bit(want.at("at"), layout_for(want.at("at"), before, after));
  EXPECT_EQ(got->at("path"), want.at("path"));
  EXPECT_EQ(got->at("bit"), bit) << where(bit) << " expected, got " << got->dump();
  EXPECT_EQ(got->at("byte"), bit / 8);
  const std::string message = got->at("message");
  EXPECT_NE(message.find(want.at("message").get<std::string>()), std::string::npos) << message;
  // The same error on standard error, with its position and path.
  const std::string text = where(bit) + " in " + want.at("path").get<std::string>() + ": ";
  EXPECT_NE(r.err.find(text), std::string::npos) << "stderr lacks '" << text << "':\n" << r.err;
}

// The diagnostics of `doc` that the unmodified stream does not have.
std::vector<Json> new_diagnostics(const Json& doc, const Json& base, const Json& ignore) {
  std::set<std::tuple<std::string, std::string, uint64_t>> known;
  const auto key = [](const Json& d) {
    return std::tuple(d.at("code").get<std::string>(), d.at("path").get<std::string>(),
                      d.at("bit").get<uint64_t>());
  };
  for (const Json& d : base.at("diagnostics")) known.insert(key(d));
  std::vector<Json> out;
  for (const Json& d : doc.at("diagnostics")) {
    if (known.count(key(d))) continue;
    if (std::find(ignore.begin(), ignore.end(), d.at("code")) != ignore.end()) continue;
    out.push_back(d);
  }
  return out;
}

void check_diagnostics(const Json& expect, const Json& doc, const Json& base,
                       const malformed::StreamLayout& before,
                       const malformed::StreamLayout& after) {
  const std::vector<Json> fresh = new_diagnostics(doc, base, expect.value("ignore", Json::array()));
  std::string listed;
  for (const Json& d : fresh) listed += "\n  " + d.dump();
  const Json want = expect.value("diagnostics", Json::array());
  for (const Json& w : want) {
    const uint64_t bit = malformed::resolve_bit(w.at("at"), layout_for(w.at("at"), before, after));
    const bool found = std::any_of(fresh.begin(), fresh.end(), [&](const Json& d) {
      return d.at("code") == w.at("code") && d.at("severity") == w.at("severity") &&
             d.at("path") == w.at("path") && d.at("bit") == bit && d.at("byte") == bit / 8;
    });
    EXPECT_TRUE(found) << "missing diagnostic " << w.at("code") << " " << w.at("severity") << " at "
                       << where(bit) << " in " << w.at("path") << "; new ones:" << listed;
  }
  if (expect.value("only_listed_diagnostics", true)) {
    EXPECT_EQ(fresh.size(), want.size()) << "new diagnostics:" << listed;
  }
}

// What was parsed is kept: the units before the damage as in the unmodified stream, and every
// unit the framing still delimits at the place the test's own layout finds it.
void check_partial_results(const Json& expect, const Json& doc, const Json& base,
                           const malformed::StreamLayout& after) {
  const Json& units = doc.at("units");
  if (expect.contains("units")) {
    EXPECT_EQ(units.size(), expect.at("units").get<size_t>());
  }
  const auto intact = expect.value("intact_before", size_t{0});
  ASSERT_LE(intact, units.size());
  for (size_t k = 0; k < intact; ++k)
    EXPECT_EQ(units[k], base.at("units")[k]) << "units[" << k << "] differs from the clean stream";
  EXPECT_GE(units.size(), after.units.size()) << "the JSON lost units the framing delimits";
  for (size_t k = 0; k < after.units.size() && k < units.size(); ++k) {
    EXPECT_EQ(units[k].at("offset"), after.units[k].header) << "units[" << k << "]";
    EXPECT_EQ(units[k].at("size"), after.units[k].size) << "units[" << k << "]";
    // Every NAL unit the framing delimits is listed at its place, after a failure too.
    const std::vector<malformed::NalLayout>& framed = after.units[k].nals;
    const Json& nals = units[k].value("nal_units", Json::array());
    EXPECT_GE(nals.size(), framed.size()) << "units[" << k << "] lost NAL units";
    for (size_t n = 0; n < framed.size() && n < nals.size(); ++n) {
      EXPECT_EQ(nals[n].value("offset", Json()), framed[n].header)
          << "units[" << k << "].nal_units[" << n << "]";
      EXPECT_EQ(nals[n].value("size", Json()), framed[n].size)
          << "units[" << k << "].nal_units[" << n << "]";
    }
  }
  // Inside the damaged unit: its NAL units before the bad one as in the clean stream, and how
  // many NAL units its JSON lists (the bad one included).
  if (expect.contains("nal_units")) {
    const Json& want = expect.at("nal_units");
    const auto k = want.at("unit").get<size_t>();
    ASSERT_LT(k, units.size());
    const Json& nals = units[k].value("nal_units", Json::array());
    EXPECT_EQ(nals.size(), want.at("count").get<size_t>()) << "units[" << k << "].nal_units";
    const auto same = want.value("intact_before", size_t{0});
    ASSERT_LE(same, nals.size());
    for (size_t n = 0; n < same; ++n)
      EXPECT_EQ(nals[n], base.at("units")[k].at("nal_units")[n])
          << "units[" << k << "].nal_units[" << n << "] differs from the clean stream";
  }
  if (expect.contains("complete")) {
    EXPECT_EQ(doc.at("summary").at("complete"), expect.at("complete"));
  }
  if (expect.contains("unit_errors")) {
    EXPECT_EQ(doc.at("summary").at("unit_errors"), expect.at("unit_errors"));
  }
}

void check_other_command(const Json& want, const CliRun& r) {
  EXPECT_EQ(r.code, want.at("exit").get<int>()) << r.err;
  if (want.contains("stderr")) {
    EXPECT_NE(r.err.find(want.at("stderr").get<std::string>()), std::string::npos) << r.err;
  }
}

TEST_P(Malformed, GivesTheDeclaredOutcome) {
  const Json& c = GetParam().spec;
  if (c.contains("known_issue")) {
    GTEST_SKIP() << "known issue: " << c.at("known_issue").get<std::string>();
  }
  const std::string stream = c.at("stream");
  if (!is_bundled(stream)) V3C_REQUIRE_STREAMS();
  const fs::path clean = stream_path(stream);
  std::vector<uint8_t> data = test::read_file(clean);
  ASSERT_FALSE(data.empty()) << clean;
  const malformed::StreamLayout before = malformed::layout_of(data);
  const std::string why = malformed::apply(c.at("corrupt"), before, data);
  ASSERT_TRUE(why.empty()) << why;
  const malformed::StreamLayout after = malformed::layout_of(data);
  const fs::path bad = dir_ / "bad.v3c";
  std::ofstream(bad, std::ios::binary)
      .write(reinterpret_cast<const char*>(data.data()), static_cast<std::streamsize>(data.size()));

  const Json& expect = c.at("expect");
  const Json& base = pristine(stream, clean);
  const CliRun r = run({"parse", bad.string()});
  EXPECT_EQ(r.code, expect.at("exit").get<int>()) << r.err;
  Json doc;
  ASSERT_NO_THROW(doc = Json::parse(r.out)) << "not one JSON document:\n" << r.out.substr(0, 500);
  if (expect.contains("error")) {
    check_error(expect.at("error"), doc, r, before, after);
  } else {
    EXPECT_FALSE(doc.contains("error")) << doc.at("error").dump();
    for (const Json& u : doc.at("units")) EXPECT_FALSE(u.contains("error")) << u.at("error").dump();
  }
  check_diagnostics(expect, doc, base, before, after);
  check_partial_results(expect, doc, base, after);
  if (expect.contains("strict_exit")) {
    EXPECT_EQ(run({"parse", "--strict", bad.string()}).code, expect.at("strict_exit").get<int>());
  }
  if (expect.contains("stats")) {
    check_other_command(expect.at("stats"), run({"stats", bad.string()}));
  }
  if (expect.contains("decode")) {
    check_other_command(expect.at("decode"), run({"decode", bad.string(), "--video", "--no-png",
                                                  "-o", (dir_ / "out").string()}));
  }
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string s = info.param.name;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Corpus, Malformed, ::testing::ValuesIn(load_cases()), case_name);

}  // namespace
}  // namespace v3c
