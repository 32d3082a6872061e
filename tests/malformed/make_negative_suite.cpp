// v3c_make_negative_suite CASES.json STREAMS_DIR OUT_DIR: the negative conformance suite. Every
// case of the malformed corpus on a V-DMC or V-PCC stream that the corpus declares invalid (`v3c
// parse` exit 3: data cut short, a size past the end, a count past what is there, a parameter set
// missing or after its use) is applied to a copy of its stream in OUT_DIR, and
// OUT_DIR/negative.json names them, each expected to be refused by a decoder (any non-zero exit).
// The cases the corpus declares valid with a diagnostic (a reserved or forbidden bit) are not
// negative streams: a decoder may decode them.
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "malformed/corrupt.hpp"
#include "malformed/layout.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: v3c_make_negative_suite CASES.json STREAMS_DIR OUT_DIR\n");
    return 1;
  }
  std::ifstream in(argv[1]);
  const Json all = Json::parse(in, nullptr, false, true);
  if (all.is_discarded()) {
    std::fprintf(stderr, "%s: not JSON\n", argv[1]);
    return 2;
  }
  const fs::path streams = argv[2], out = argv[3];
  fs::create_directories(out);
  Json suite;
  suite["suite"] = "negative";
  suite["version"] = "1";
  suite["description"] =
      "Corrupted copies of the V-DMC and V-PCC streams of ../shared/streams, one corruption each "
      "(the "
      "malformed corpus, tests/malformed/cases.json): streams a decoder must refuse.";
  suite["streams"] = Json::array();
  for (const Json& c : all.at("cases")) {
    const std::string stream = c.at("stream");
    if (stream.starts_with("example/") || c.at("expect").at("exit") != 3) continue;
    std::ifstream file(streams / stream, std::ios::binary);
    std::vector<uint8_t> data((std::istreambuf_iterator<char>(file)), {});
    if (data.empty()) {
      std::fprintf(stderr, "cannot read %s\n", (streams / stream).c_str());
      return 2;
    }
    const v3c::malformed::StreamLayout layout = v3c::malformed::layout_of(data);
    if (const std::string why = v3c::malformed::apply(c.at("corrupt"), layout, data);
        !why.empty()) {
      std::fprintf(stderr, "%s: %s\n", c.at("name").get<std::string>().c_str(), why.c_str());
      return 2;
    }
    const std::string name = c.at("name");
    const std::string file_name = name + fs::path(stream).extension().string();
    std::ofstream(out / file_name, std::ios::binary)
        .write(reinterpret_cast<const char*>(data.data()),
               static_cast<std::streamsize>(data.size()));
    suite["streams"].push_back(
        {{"name", name},
         {"path", file_name},
         {"expect", {{"result", "error"}}},
         {"source",
          fmt::format("tests/malformed/cases.json, case {} ({}): {}", name,
                      c.at("category").get<std::string>(), c.at("why").get<std::string>())}});
  }
  std::ofstream(out / "negative.json") << suite.dump(2) << "\n";
  std::printf("%zu negative streams in %s\n", suite["streams"].size(), out.c_str());
  return 0;
}
