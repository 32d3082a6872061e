// v3c: bitstream conformance and analysis for V3C (ISO/IEC 23090-5) and V-DMC (ISO/IEC 23090-29).
#include <fmt/format.h>
#include <malloc.h>

#include <new>
#include <string>
#include <system_error>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "v3c/decoder/basemesh/draco.hpp"
#include "v3c/decoder/video/hevc_tool_support.hpp"
#include "v3c/decoder/video/png_writer.hpp"

namespace {

constexpr const char* kMainHelp = R"(Usage: v3c <command> [options]

Bitstream conformance and analysis for V3C (ISO/IEC 23090-5: V-PCC) and V-DMC
(ISO/IEC 23090-29).

Commands:
  parse FILE      every V3C unit and syntax element, as JSON, NDJSON or a text trace
  rewrite FILE    parse, then write back through the syntax writer (byte-exact for valid streams)
  extract FILE    one video sub-bitstream (--unit avd|gvd|ovd|pvd) as an Annex-B HEVC stream
  decode FILE     reconstruct a V-DMC stream's meshes and textures (OBJ, MTL, PNG or PLY) and
                  the reference decoder's conformance logs; the video sub-bitstreams (--video)
                  to YUV, PNG and picture hashes; the base meshes (--base-mesh)
  conform FILE    decode a stream and compare its conformance logs with the reference
                  decoder's (--reference-logs DIR), key by key, naming the first difference
  stats FILE      where the bits go: per unit, NAL unit, structure, element, frame and picture,
                  as JSON, CSV, a text table or an HTML report
  diff A B        two streams element by element, with the bit cost delta of each structure
  check FILE...   is each stream valid? one verdict line a file, with its first errors
  hash FILE...    the conformance hashes of decoded meshes (.ply, .obj) and images (.png)

Run 'v3c <command> --help' (or 'v3c help <command>') for the options of a command. An input
FILE of - is standard input; -o - is standard output. No command writes over one of its
inputs, and a file it writes appears only once it is whole.
Exit codes: 0 ok, 1 usage, 2 input/output error, 3 invalid bitstream; diff: 4 the streams
differ; conform: 4 a log differs.
)";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "help") args = {args[1], "--help"};  // v3c help CMD
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    fmt::print(args.empty() ? stderr : stdout, "{}", kMainHelp);
    return args.empty() ? v3c::cli::kUsage : v3c::cli::kOk;
  }
  if (args[0] == "--version") {
    fmt::print(
        "v3c {}\nlibavcodec {}\nlibdraco {}\n{} (for PNG; loaded when an image is written)\n",
        V3C_VERSION, v3c::video::libavcodec_version(), v3c::decoder::draco_version(),
        v3c::video::image_library_version());
    return v3c::cli::kOk;
  }
  // Pictures, images and meshes of a few MB are allocated and freed every frame: taken from the
  // heap instead of mapped afresh each time, most cost no page faults after the first frame.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  // One heap for every thread: memory a writer frees serves the decoder's next frame.
  mallopt(M_ARENA_MAX, 1);
  const std::string command = args[0];
  args.erase(args.begin());
  const auto run = [&]() -> int (*)(const std::vector<std::string>&) {
    if (command == "parse") return v3c::cli::parse_command;
    if (command == "rewrite") return v3c::cli::rewrite_command;
    if (command == "extract") return v3c::cli::extract_command;
    if (command == "decode") return v3c::cli::decode_command;
    if (command == "stats") return v3c::cli::stats_command;
    if (command == "diff") return v3c::cli::diff_command;
    if (command == "check") return v3c::cli::check_command;
    if (command == "conform") return v3c::cli::conform_command;
    if (command == "hash") return v3c::cli::hash_command;
    return nullptr;
  }();
  if (!run) {
    fmt::print(stderr, "v3c: error: unknown command '{}' (see v3c --help)\n", command);
    return v3c::cli::kUsage;
  }
  // The writers print with fmt, which throws when a write fails (a full disk, /dev/full); the
  // output's temporary file is gone by the time this catches it.
  try {
    return run(args);
  } catch (const std::system_error& e) {
    v3c::cli::print_error(
        fmt::format("writing {} failed: {}", v3c::cli::Output::last_opened(), e.what()));
  } catch (const std::bad_alloc&) {
    v3c::cli::print_error("out of memory (see --max-memory)");
  }
  return v3c::cli::kIo;
}
