#include "v3c/conformance/runner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <map>
#include <set>

#include <fmt/format.h>

#include "v3c/conformance/level_limits.hpp"
#include "v3c/conformance/log_files.hpp"
#include "v3c/decoder/atlas/atlas_hash_stream.hpp"
#include "v3c/decoder/sha256.hpp"
#include "v3c/parser/stream_check.hpp"

namespace v3c::conformance {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

constexpr size_t kMaxMessages = 64 * 1024;

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// What one stream needs before its decoder runs.
struct Prepared {
  size_t index = 0;
  fs::path stream;
  std::vector<ExpectedCheck> expected;
  MeshRequest meshes;
  std::string command;  // empty: the in-process decoder
};

struct Running {
  Prepared job;
  pid_t pid = -1;
  int result_fd = -1, messages_fd = -1;
  std::string result, messages;
  size_t messages_dropped = 0;
  fs::path out_dir;
  Clock::time_point start;
};

bool write_all(int fd, const std::string& s) {
  size_t at = 0;
  while (at < s.size()) {
    const ssize_t n = ::write(fd, s.data() + at, s.size() - at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    at += static_cast<size_t>(n);
  }
  return true;
}

// In the child: decode, collect, report on `result_fd`; never returns.
[[noreturn]] void child(const Prepared& job, const fs::path& out_dir, const SuiteStream& stream,
                        const RunOptions& options, int result_fd) {
  DecoderOutput out;
  const auto start = Clock::now();
  // One mapping of the stream for its own checks (pages released by a pass are read again by
  // the next).
  if (InputFile file; file.open(job.stream.string()).ok()) {
    if (!stream.sha256.empty() && options.verify_sha256)
      out.stream_sha256 = decoder::sha256_hex(file.data());
    const std::optional<StreamLevel> level = stream_level(file.data());
    out.vpcc = level && !level->vdmc;
    if (options.level_checks) out.level = level;
    if (options.stream_checks && !stream.expect_error) {
      // Every error listed (diagnostics are kept up to a number per code): their codes.
      const StreamValidity v = check_stream(file, {}, false, SIZE_MAX);
      out.parse_errors = v.errors;
      if (!v.listed.empty())
        out.first_parse_error = v.listed.front().message + " [" + v.listed.front().code + "]";
      std::set<std::string> codes;
      for (const StreamFinding& f : v.listed) codes.insert(f.code);
      out.parse_error_codes.assign(codes.begin(), codes.end());
      std::string error;
      const auto at = rewrite_difference(file, {}, error);
      out.rewrite = !error.empty() ? "not written: " + error
                    : at           ? "differs at byte " + std::to_string(*at)
                                   : "byte for byte";
      decoder::StreamHashChecks hashes;
      (void)decoder::check_stream_atlas_hashes(file.data(), {}, hashes);  // parse errors: above
      for (const decoder::FrameHashCheck& f : hashes.checks) {
        const decoder::AtlasHashCheck& c = f.check;
        out.hash_sei.push_back({f.atlas_id, f.frame_index,
                                c.tile_id ? fmt::format("{} {}", c.unit, *c.tile_id) : c.unit,
                                c.type, c.signalled, c.computed, c.not_supported});
      }
    }
  }
  if (job.command.empty()) {
    options.own(job.stream, out_dir, job.meshes, out);
  } else {
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::dup2(STDERR_FILENO, STDOUT_FILENO);
      ::execl("/bin/sh", "sh", "-c", job.command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    int status = 0;
    while (pid > 0 && ::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (pid < 0) {
      out.exit_code = 127;
    } else if (WIFEXITED(status)) {
      out.exit_code = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
      out.signal = WTERMSIG(status);
    }
  }
  collect_outputs(out_dir, job.meshes, out);
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::fflush(stderr);
  ::_exit(write_all(result_fd, output_json(out)) ? 0 : 1);
}

void read_some(int& fd, std::string& into, size_t cap, size_t* dropped) {
  char buffer[65536];
  const ssize_t n = ::read(fd, buffer, sizeof buffer);
  if (n < 0 && (errno == EINTR || errno == EAGAIN)) return;
  if (n <= 0) {
    ::close(fd);
    fd = -1;
    return;
  }
  const size_t take = std::min(static_cast<size_t>(n), cap - std::min(cap, into.size()));
  into.append(buffer, take);
  if (dropped) *dropped += static_cast<size_t>(n) - take;
}

}  // namespace

std::string expand_command(const std::string& command_template, const fs::path& stream,
                           const fs::path& out_dir, const std::string& name) {
  const std::map<std::string, std::string> fields = {
      {"{stream}", shell_quote(fs::absolute(stream).string())},
      {"{outdir}", shell_quote(fs::absolute(out_dir).string())},
      {"{name}", shell_quote(name)},
      {"{stem}", shell_quote(stream.stem().string())}};
  std::string out;
  for (size_t i = 0; i < command_template.size();) {
    bool replaced = false;
    for (const auto& [field, value] : fields)
      if (command_template.compare(i, field.size(), field) == 0) {
        out += value;
        i += field.size();
        replaced = true;
        break;
      }
    if (!replaced) out += command_template[i++];
  }
  return out;
}

std::vector<StreamResult> run_suite(const Suite& suite, const RunOptions& options) {
  std::vector<std::optional<StreamResult>> results(suite.streams.size());
  size_t done = 0;
  auto finished = [&](size_t i, StreamResult r) {
    results[i] = std::move(r);
    ++done;
    if (options.progress) options.progress(*results[i], done, suite.streams.size());
  };

  std::vector<Prepared> queue;
  for (size_t i = 0; i < suite.streams.size(); ++i) {
    const SuiteStream& s = suite.streams[i];
    if (!s.skip.empty()) {
      finished(i, not_run(s, StreamVerdict::skipped, s.skip));
      continue;
    }
    Prepared p;
    p.index = i;
    p.stream = resolve(options.streams_dir, s.path);
    if (std::error_code ec; !fs::is_regular_file(p.stream, ec)) {
      finished(i, not_run(s, StreamVerdict::error,
                          "no stream file " + p.stream.string() +
                              (fs::path(s.path).is_absolute()
                                   ? ""
                                   : " (a relative path starts at --streams-dir, by default the "
                                     "suite's folder)")));
      continue;
    }
    p.expected = s.checks;
    if (!s.reference_logs.empty()) {
      std::string stem = p.stream.stem().string();
      std::vector<fs::path> files;
      Status st = find_logs(resolve(options.streams_dir, s.reference_logs), stem, files);
      if (st.ok()) st = log_checks(files, p.expected);
      if (!st.ok()) {
        finished(i, not_run(s, StreamVerdict::error, st.error().message));
        continue;
      }
    }
    std::set<int> digits;
    for (const ExpectedCheck& c : p.expected)
      if (c.kind == "mesh" && c.key.starts_with("rounded"))
        digits.insert(std::atoi(c.key.c_str() + 7));
    p.meshes.digits.assign(digits.begin(), digits.end());
    p.meshes.textures = std::any_of(p.expected.begin(), p.expected.end(),
                                    [](const ExpectedCheck& c) { return c.kind == "texture"; });
    if (s.tolerance) {
      if (s.reference_meshes.empty()) {
        finished(i, not_run(s, StreamVerdict::error,
                            "the stream has a tolerance but no reference_meshes to apply it to"));
        continue;
      }
      p.meshes.reference_meshes = resolve(options.streams_dir, s.reference_meshes);
      p.meshes.reference_prefix = p.stream.stem().string() + "_";
    }
    p.command = !s.decoder.empty()         ? s.decoder
                : !options.decoder.empty() ? options.decoder
                                           : suite.decoder;
    queue.push_back(std::move(p));
  }

  std::string scratch_template = (fs::temp_directory_path() / "v3c-conform-XXXXXX").string();
  if (!::mkdtemp(scratch_template.data())) {
    for (const Prepared& p : queue)
      finished(p.index,
               not_run(suite.streams[p.index], StreamVerdict::error,
                       "cannot make a scratch directory in " + fs::temp_directory_path().string()));
    queue.clear();
  }
  const fs::path scratch = scratch_template;

  std::vector<Running> running;
  size_t next = 0;
  const unsigned jobs = std::max(1u, options.jobs);
  auto start_job = [&](Prepared job) {
    Running r;
    r.out_dir = scratch / std::to_string(job.index);
    std::error_code ec;
    fs::create_directories(r.out_dir, ec);
    const SuiteStream& s = suite.streams[job.index];
    if (!job.command.empty())
      job.command = expand_command(job.command, job.stream, r.out_dir, s.name);
    int result_pipe[2], message_pipe[2];
    if (::pipe2(result_pipe, O_CLOEXEC) != 0) {
      finished(job.index, not_run(s, StreamVerdict::error, "cannot make a pipe"));
      return;
    }
    if (::pipe2(message_pipe, O_CLOEXEC) != 0) {
      ::close(result_pipe[0]);
      ::close(result_pipe[1]);
      finished(job.index, not_run(s, StreamVerdict::error, "cannot make a pipe"));
      return;
    }
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::setpgid(0, 0);
      ::close(result_pipe[0]);
      ::close(message_pipe[0]);
      ::dup2(message_pipe[1], STDERR_FILENO);
      const int null = ::open("/dev/null", O_RDWR);
      if (null >= 0) {
        ::dup2(null, STDIN_FILENO);
        ::dup2(null, STDOUT_FILENO);
      }
      child(job, r.out_dir, s, options, result_pipe[1]);
    }
    ::close(result_pipe[1]);
    ::close(message_pipe[1]);
    if (pid < 0) {
      ::close(result_pipe[0]);
      ::close(message_pipe[0]);
      finished(job.index, not_run(s, StreamVerdict::error, "cannot start a process"));
      return;
    }
    ::setpgid(pid, pid);
    r.pid = pid;
    r.result_fd = result_pipe[0];
    r.messages_fd = message_pipe[0];
    r.start = Clock::now();
    r.job = std::move(job);
    running.push_back(std::move(r));
  };
  auto end_job = [&](Running& r, bool timed_out) {
    if (timed_out) ::kill(-r.pid, SIGKILL);
    int status = 0;
    while (::waitpid(r.pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (timed_out) ::kill(-r.pid, SIGKILL);  // what the decoder left behind in its group
    for (int* fd : {&r.result_fd, &r.messages_fd})
      if (*fd >= 0) {
        ::close(*fd);
        *fd = -1;
      }
    DecoderOutput out;
    const double seconds = std::chrono::duration<double>(Clock::now() - r.start).count();
    if (timed_out) {
      out.timed_out = true;
      out.seconds = seconds;
    } else if (!read_output_json(r.result, out).ok()) {
      // The child died before it reported: the decoder crashed it (our own, in process).
      out = DecoderOutput{};
      out.seconds = seconds;
      if (WIFSIGNALED(status))
        out.signal = WTERMSIG(status);
      else
        out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      if (!out.signal) out.signal = SIGABRT;
    }
    out.messages = std::move(r.messages);
    if (r.messages_dropped)
      out.messages += "\n(" + std::to_string(r.messages_dropped) + " more bytes of messages)";
    std::error_code ec;
    fs::remove_all(r.out_dir, ec);
    const SuiteStream& s = suite.streams[r.job.index];
    finished(r.job.index, judge(s, r.job.expected, std::move(out), options.fps));
  };

  while (next < queue.size() || !running.empty()) {
    while (running.size() < jobs && next < queue.size()) start_job(std::move(queue[next++]));
    if (running.empty()) continue;
    std::vector<pollfd> fds;
    for (const Running& r : running) {
      fds.push_back({r.result_fd, POLLIN, 0});
      fds.push_back({r.messages_fd, POLLIN, 0});
    }
    ::poll(fds.data(), fds.size(), 100);
    for (size_t k = 0; k < running.size(); ++k) {
      Running& r = running[k];
      if (r.result_fd >= 0 && (fds[2 * k].revents & (POLLIN | POLLHUP | POLLERR)))
        read_some(r.result_fd, r.result, SIZE_MAX, nullptr);
      if (r.messages_fd >= 0 && (fds[2 * k + 1].revents & (POLLIN | POLLHUP | POLLERR)))
        read_some(r.messages_fd, r.messages, kMaxMessages, &r.messages_dropped);
    }
    for (size_t k = 0; k < running.size();) {
      Running& r = running[k];
      const bool over =
          std::chrono::duration<double>(Clock::now() - r.start).count() > options.timeout_seconds;
      if ((r.result_fd < 0 && r.messages_fd < 0) || over) {
        end_job(r, over && (r.result_fd >= 0 || r.messages_fd >= 0));
        running.erase(running.begin() + static_cast<long>(k));
      } else {
        ++k;
      }
    }
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);
  std::vector<StreamResult> out;
  for (auto& r : results) out.push_back(std::move(*r));
  return out;
}

}  // namespace v3c::conformance
