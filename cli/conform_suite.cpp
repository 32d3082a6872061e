#include "conform_suite.hpp"

#include <fmt/format.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <thread>

#include "command_line.hpp"
#include "decode_frames.hpp"
#include "limit_options.hpp"
#include "output.hpp"
#include "v3c/conformance/log_entries.hpp"
#include "v3c/conformance/log_files.hpp"
#include "v3c/conformance/reports.hpp"
#include "v3c/conformance/runner.hpp"
#include "v3c/decoder/mesh/mesh_hash.hpp"
#include "v3c/decoder/mesh/mesh_reading.hpp"
#include "v3c/decoder/sha256.hpp"
#include "v3c/parser/stream.hpp"
#include "v3c/syntax/v3c/names.hpp"

namespace v3c::cli {
namespace {

namespace fs = std::filesystem;
namespace cf = conformance;

std::string machine() {
  utsname u{};
  std::string host = "unknown";
  if (::uname(&u) == 0) host = fmt::format("{} {} {}", u.nodename, u.sysname, u.machine);
  return fmt::format("{}, {} cores", host, std::thread::hardware_concurrency());
}

// Writes `text` to `path` (through Output: a failed run leaves no partial file).
bool write_text(const std::string& path, const std::string& text) {
  Output out;
  if (out.open(path, false, {}) != kOk) return false;
  if (std::fwrite(text.data(), 1, text.size(), out.file()) != text.size()) {
    print_error("cannot write " + path);
    return false;
  }
  return out.commit();
}

// v3c's own decoder, in the runner's child process: its logs in memory, and its meshes as exact
// PLY files in `out_dir` where the suite has mesh values.
cf::InProcessDecoder own_decoder(const Limits& limits) {
  return [limits](const fs::path& stream, const fs::path& out_dir, const cf::MeshRequest& meshes,
                  cf::DecoderOutput& out) {
    InputFile input;
    if (!open_input(stream.string(), input)) {
      out.exit_code = kIo;
      return;
    }
    std::vector<decoder::ConformanceLog> logs;
    FrameOutputs o;
    o.stem = stream.stem().string();
    o.limits = limits;
    o.collected = &logs;
    o.not_supported = &out.not_supported;
    if (meshes.wanted()) {
      o.meshes = out_dir;
      o.ply = true;
      o.textures = meshes.textures;
    }
    out.exit_code = decode_frames(input, o);
    for (decoder::ConformanceLog& l : logs)
      out.logs.push_back({l.atlas_id, l.kind, std::move(l.text)});
  };
}

}  // namespace

int run_suite_command(const Args& args, const std::vector<std::string>& argv) {
  const auto format = format_option(args, {"text", "json"});
  if (!format) return kUsage;
  std::optional<uint64_t> jobs = std::max(1u, std::thread::hardware_concurrency());
  std::optional<uint64_t> timeout = 600;
  std::optional<uint64_t> fps = 30;
  if (!number_option(args, "--jobs", 1, 256, jobs) ||
      !number_option(args, "--timeout", 1, 86400, timeout) ||
      !number_option(args, "--fps", 1, 1000, fps))
    return kUsage;
  const std::string suite_path = args.positional()[0];
  InputFile file;
  if (!open_input(suite_path, file)) return kIo;
  cf::Suite suite;
  const auto bytes = file.data();
  if (const Status st =
          cf::read_suite({reinterpret_cast<const char*>(bytes.data()), bytes.size()}, suite);
      !st.ok()) {
    print_error(suite_path + ": " + st.error().message);
    return kInvalid;
  }
  std::vector<std::string> only = args.values("--only");
  if (!only.empty()) {
    std::erase_if(suite.streams, [&](const cf::SuiteStream& s) {
      return std::find(only.begin(), only.end(), s.name) == only.end();
    });
    if (suite.streams.empty()) {
      print_error("no stream of the suite is named by --only");
      return kUsage;
    }
  }
  Output out;
  if (const int e = out.open(args.value("--output"), false, {&file}); e != kOk) return e;

  cf::RunOptions options;
  options.streams_dir =
      args.value("--streams-dir").value_or(fs::path(suite_path).parent_path().string());
  if (options.streams_dir.empty()) options.streams_dir = ".";
  options.decoder = args.value("--decoder").value_or("");
  Limits limits;
  if (!read_limits(args, limits)) return kUsage;
  options.own = own_decoder(limits);
  options.jobs = static_cast<unsigned>(*jobs);
  options.timeout_seconds = static_cast<double>(*timeout);
  options.fps = static_cast<unsigned>(*fps);
  options.level_checks = !args.has("--no-level-checks");
  options.stream_checks = !args.has("--no-stream-checks");
  const bool terminal = ::isatty(::fileno(stderr)) != 0;
  options.progress = [&](const cf::StreamResult& r, size_t done, size_t total) {
    if (terminal)
      fmt::print(stderr, "\r\033[Kv3c: {}/{} {} {}", done, total, cf::word(r.verdict), r.name);
  };
  const auto start = std::chrono::steady_clock::now();
  const std::vector<cf::StreamResult> results = cf::run_suite(suite, options);
  if (terminal) fmt::print(stderr, "\r\033[K");

  cf::RunInfo info;
  info.suite = suite.name;
  info.suite_version = suite.version;
  info.tool_version = std::string("v3c ") + V3C_VERSION;
  std::string command = "v3c conform";
  for (const std::string& a : argv) command += " " + a;
  info.command_line = command;
  info.machine = machine();
  info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::string report =
      *format == "json" ? cf::json_report(results, info) : cf::text_report(results, info);
  if (std::fwrite(report.data(), 1, report.size(), out.file()) != report.size() || !out.commit())
    return kIo;
  if (const auto junit = args.value("--junit");
      junit && !write_text(*junit, cf::junit_report(results, info)))
    return kIo;
  if (const auto html = args.value("--html");
      html && !write_text(*html, cf::html_report(results, info)))
    return kIo;
  if (const auto md = args.value("--markdown");
      md && !write_text(*md, cf::markdown_report(results, info)))
    return kIo;
  if (*format == "json" || args.value("--output"))
    fmt::print(stderr, "v3c: {}\n", cf::summary_line(results));
  const bool conforms = std::all_of(results.begin(), results.end(), [](const cf::StreamResult& r) {
    return cf::acceptable(r.verdict);
  });
  return conforms ? kOk : kNonConforming;
}

namespace {

// The profile, toolset and level the stream's first VPS signals.
void read_profile(const InputFile& input, cf::SuiteStream& s) {
  Stream stream(input.data(), ParseOptions{.depth = Depth::nal, .limits = {}});
  Status st = stream.read_header();
  for (UnitRef unit; st.ok() && stream.next(unit, st);) {
    const V3cParameterSet* vps = stream.vps_of(unit->unit.header);
    if (!vps) continue;
    const ProfileTierLevel& p = vps->ptl;
    const uint64_t idc = p.ptl_profile_codec_group_idc;
    const bool vdmc = names::is_vdmc_toolset(p.ptl_profile_toolset_idc);
    const char* group = names::codec_group(vdmc ? names::vdmc_video_codec_group(idc) : idc);
    const std::string video = group ? group : fmt::format("codec group {}", idc);
    s.profile = vdmc ? fmt::format("{}, non-video codec group {}", video,
                                   names::vdmc_non_video_codec_group(idc))
                     : video;
    const char* tools = names::toolset(p.ptl_profile_toolset_idc);
    s.toolset = tools ? tools : fmt::format("toolset {}", p.ptl_profile_toolset_idc);
    s.level = fmt::format("{:g}", p.ptl_level_idc / 30.0);
    return;
  }
}

std::string relative_to(const fs::path& path, const fs::path& base) {
  std::error_code ec;
  const fs::path r = fs::relative(fs::absolute(path), fs::absolute(base), ec);
  return ec || r.empty() ? fs::absolute(path).string() : r.generic_string();
}

std::string today() {
  const std::time_t t = std::time(nullptr);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d", std::gmtime(&t));
  return buffer;
}

}  // namespace

int make_suite_command(const Args& args) {
  const auto output = args.value("--output");
  if (!output) {
    print_error("--make-suite writes a manifest: give -o SUITE.json");
    return kUsage;
  }
  std::optional<uint64_t> digits = 6;
  if (!number_option(args, "--digits", 1, 17, digits)) return kUsage;
  std::optional<cf::Tolerance> tolerance;
  if (const auto t = args.value("--tolerance")) {
    cf::Tolerance tol;
    const size_t comma = t->find(',');
    try {
      tol.position = std::stod(t->substr(0, comma));
      tol.texcoord = comma == std::string::npos ? tol.position : std::stod(t->substr(comma + 1));
    } catch (const std::exception&) {
      print_error("--tolerance takes POSITION[,TEXCOORD], numbers: " + *t);
      return kUsage;
    }
    if (!(tol.position >= 0) || !(tol.texcoord >= 0)) {
      print_error("--tolerance takes non-negative numbers: " + *t);
      return kUsage;
    }
    tolerance = tol;
  }
  const auto meshes_dir = args.value("--reference-meshes");
  if (tolerance && !meshes_dir) {
    print_error("--tolerance compares with reference meshes: give --reference-meshes DIR");
    return kUsage;
  }
  const bool by_reference = args.has("--by-reference");
  const auto textures_dir = args.value("--reference-textures");
  const fs::path base = args.value("--streams-dir")
                            .value_or(fs::path(*output).parent_path().empty()
                                          ? "."
                                          : fs::path(*output).parent_path().string());

  cf::Suite suite;
  suite.name = args.value("--name").value_or(fs::path(*output).stem().string());
  suite.version = args.value("--suite-version").value_or("1");
  suite.description = args.value("--description").value_or("");
  std::vector<InputFile> inputs(args.positional().size());
  for (size_t i = 0; i < args.positional().size(); ++i) {
    const fs::path path = args.positional()[i];
    InputFile& input = inputs[i];
    if (!open_input(path.string(), input)) return kIo;
    cf::SuiteStream s;
    s.name = path.stem().string();
    s.path = relative_to(path, base);
    s.sha256 = decoder::sha256_hex(input.data());
    read_profile(input, s);
    // The stream's folder, or --reference-logs with {stem} replaced by the stream's name.
    std::string logs_arg =
        args.value("--reference-logs")
            .value_or(path.parent_path().empty() ? "." : path.parent_path().string());
    for (size_t at; (at = logs_arg.find("{stem}")) != std::string::npos;)
      logs_arg.replace(at, 6, s.name);
    const fs::path logs_dir = logs_arg;
    std::string stem = s.name;
    std::vector<fs::path> files;
    if (const Status st = cf::find_logs(logs_dir, stem, files); !st.ok()) {
      print_error(st.error().message);
      return kIo;
    }
    std::vector<std::string> names;
    for (const fs::path& f : files) names.push_back(f.filename().string());
    if (by_reference) {
      s.reference_logs = relative_to(logs_dir, base);
    } else if (const Status st = cf::log_checks(files, s.checks); !st.ok()) {
      print_error(st.error().message);
      return kIo;
    }
    s.source = fmt::format("{} conformance logs of the reference decoder in {} ({}), {}",
                           files.size(), relative_to(logs_dir, base),
                           by_reference ? "read at each run" : "copied here", today());
    if (meshes_dir) {
      // The reference meshes of this stream: <stem>_<frame>... files in the directory.
      size_t found = 0;
      std::error_code ec;
      std::vector<fs::path> mesh_files;
      for (const auto& e : fs::directory_iterator(*meshes_dir, ec)) {
        const std::string name = e.path().filename().string();
        if (name.starts_with(stem + "_") && decoder::is_mesh_file_name(name) &&
            name.find("basemesh") == std::string::npos && cf::frame_of_file_name(name))
          mesh_files.push_back(e.path());
      }
      std::sort(mesh_files.begin(), mesh_files.end());
      for (const fs::path& m : mesh_files) {
        InputFile mesh_file;
        if (!open_input(m.string(), mesh_file)) return kIo;
        decoder::Mesh mesh;
        if (const Status st =
                decoder::read_mesh_file(m.filename().string(), mesh_file.data(), mesh);
            !st.ok()) {
          print_error(m.string() + ": " + st.error().message);
          return kInvalid;
        }
        const std::string name = m.filename().string();
        const uint32_t atlas = cf::atlas_of_file_name(name);
        s.checks.push_back({"mesh", cf::frame_of_file_name(name),
                            cf::atlas_component(atlas, "mesh"), fmt::format("rounded{}", *digits),
                            decoder::rounded_md5(mesh, static_cast<int>(*digits))});
        ++found;
      }
      if (found == 0) {
        print_error(fmt::format("no mesh file of {} in {}", stem, *meshes_dir));
        return kIo;
      }
      s.source += fmt::format("; the rounded hashes of {} reference meshes in {}", found,
                              relative_to(*meshes_dir, base));
      if (tolerance) {
        s.reference_meshes = relative_to(*meshes_dir, base);
        s.tolerance = tolerance;
      }
    }
    if (textures_dir) {
      // The reference textures of this stream: <stem>_<frame>... PNG files in the directory.
      std::vector<fs::path> pngs;
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(*textures_dir, ec)) {
        const std::string name = e.path().filename().string();
        if (name.starts_with(stem + "_") && name.ends_with(".png") && cf::frame_of_file_name(name))
          pngs.push_back(e.path());
      }
      std::sort(pngs.begin(), pngs.end());
      for (const fs::path& png : pngs) {
        cf::DecodedTexture t;
        cf::texture_hashes(png, t);
        if (!t.error.empty()) {
          print_error(png.string() + ": " + t.error);
          return kInvalid;
        }
        const std::string name = png.filename().string();
        const uint32_t atlas = cf::atlas_of_file_name(name);
        const std::string component = cf::atlas_component(atlas, "texture");
        const auto frame = cf::frame_of_file_name(name);
        s.checks.push_back(
            {"texture", frame, component, "size", fmt::format("{}x{}", t.width, t.height)});
        for (size_t k = 0; k < 3; ++k)
          s.checks.push_back({"texture", frame, component, std::string(1, "RGB"[k]), t.planes[k]});
      }
      if (!pngs.empty())
        s.source += fmt::format("; the plane MD5s of {} reference textures in {}", pngs.size(),
                                relative_to(*textures_dir, base));
    }
    s.known_errors = args.values("--known-error");
    suite.streams.push_back(std::move(s));
  }
  if (suite.streams.empty()) {
    print_error("--make-suite takes the streams of the suite");
    return kUsage;
  }
  return write_text(*output, cf::suite_json(suite)) ? kOk : kIo;
}

}  // namespace v3c::cli
