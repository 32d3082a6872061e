// The replay tool's main(): see fuzz_main.hpp.
#include "fuzz_main.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace v3c::fuzz {
namespace {

StructureMutator g_mutator = nullptr;

struct Replay {
  unsigned mutations = 0;
  std::filesystem::path save;  // where the mutated inputs go, if anywhere
  int inputs = 0;
  int mutated = 0;

  void file(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(in),
                               std::istreambuf_iterator<char>()};
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
    ++inputs;
    if (!g_mutator) return;
    for (unsigned k = 0; k < mutations; ++k) {
      std::vector<uint8_t> m = bytes;
      m.resize(2 * bytes.size() + 64);
      const size_t n = g_mutator(m.data(), bytes.size(), m.size(), k);
      if (n == 0) continue;
      m.resize(n);
      if (!save.empty()) {
        std::filesystem::create_directories(save);
        const auto name = p.filename().string() + ".m" + std::to_string(k);
        std::ofstream(save / name, std::ios::binary)
            .write(reinterpret_cast<const char*>(m.data()), static_cast<std::streamsize>(n));
      }
      LLVMFuzzerTestOneInput(m.data(), m.size());
      ++mutated;
    }
  }
};

}  // namespace

bool register_structure_mutator(StructureMutator m) {
  g_mutator = m;
  return true;
}
StructureMutator structure_mutator() { return g_mutator; }

}  // namespace v3c::fuzz

int main(int argc, char** argv) {
  v3c::fuzz::Replay replay;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--mutate") == 0 && i + 1 < argc) {
      replay.mutations = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
      continue;
    }
    if (std::strcmp(argv[i], "--save") == 0 && i + 1 < argc) {
      replay.save = argv[++i];
      continue;
    }
    const std::filesystem::path p(argv[i]);
    if (std::filesystem::is_directory(p)) {
      for (const auto& e : std::filesystem::recursive_directory_iterator(p))
        if (e.is_regular_file()) replay.file(e.path());
    } else if (std::filesystem::is_regular_file(p)) {
      replay.file(p);
    } else {
      std::fprintf(stderr, "%s: no such file or folder\n", argv[i]);
      return 2;
    }
  }
  std::printf("replayed %d inputs and %d structure-aware mutations without a crash\n",
              replay.inputs, replay.mutated);
  return 0;
}
