#include "support/stage_dumps.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "support/streams.hpp"

namespace v3c::test {
namespace {

template <class T, size_t N>
bool read_rows(std::istream& in, size_t count, std::vector<std::array<T, N>>& out) {
  out.resize(count);
  std::string word;
  for (auto& row : out)
    for (T& x : row) {
      if (!(in >> word)) return false;
      char* end = nullptr;
      if constexpr (std::is_floating_point_v<T>) {
        x = std::strtod(word.c_str(), &end);
      } else {
        x = static_cast<T>(std::strtol(word.c_str(), &end, 10));
      }
      if (end == word.c_str() || *end) return false;
    }
  return true;
}

}  // namespace

bool read_stage_mesh(const std::filesystem::path& path, StageMesh& out, std::string& error) {
  std::ifstream in(path);
  std::string w[8];
  for (std::string& s : w) in >> s;
  if (w[0] != "vertices" || w[2] != "triangles" || w[4] != "texcoords" || w[6] != "textriangles") {
    error = "no mesh header";
    return false;
  }
  const auto n = [&](int i) { return static_cast<size_t>(std::stoull(w[i])); };
  if (!read_rows(in, n(1), out.positions) || !read_rows(in, n(3), out.triangles) ||
      !read_rows(in, n(5), out.texcoords) || !read_rows(in, n(7), out.texcoord_triangles)) {
    error = "the file ends before its counts or holds something not a number";
    return false;
  }
  return true;
}

bool read_stage_rows(const std::filesystem::path& path, size_t columns,
                     std::vector<std::vector<double>>& out, std::string& error) {
  std::ifstream in(path);
  out.clear();
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    std::istringstream words(line);
    std::vector<double> row;
    for (std::string w; words >> w;) {
      char* end = nullptr;
      row.push_back(std::strtod(w.c_str(), &end));
      if (end == w.c_str() || *end) {
        error = "not a number: " + w;
        return false;
      }
    }
    if (row.size() != columns) {
      error = "a line of " + std::to_string(row.size()) + " values";
      return false;
    }
    out.push_back(std::move(row));
  }
  return true;
}

std::vector<std::filesystem::path> streams_with_stage_dumps() {
  std::vector<std::filesystem::path> out;
  for (const auto& path : all_v3c_streams())
    if (std::filesystem::exists(path.parent_path() / "stages" / "stages.tar.xz"))
      out.push_back(path);
  return out;
}

}  // namespace v3c::test
