// v3c hash: the hashes a conformance check compares, of decoded mesh and image files.
#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "command_line.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "v3c/conformance/decoder_output.hpp"
#include "v3c/decoder/mesh/mesh_hash.hpp"
#include "v3c/decoder/mesh/mesh_reading.hpp"
#include "v3c/decoder/video/raw_video.hpp"

namespace v3c::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kHashHelp = R"(Usage: v3c hash FILE... [options]

The hashes of decoded files (docs/hashes.md):
  - a mesh (.ply, .obj): "md5", the reference decoder's conformance MD5 of it (positions,
    triangles, texture coordinates, their triangles; exact when the file carries the exact
    doubles, as v3c's and the reference decoder's PLY files do), and "rounded<N>", the MD5 of
    its values rounded to N significant digits (default 6), which OBJ files printed at that
    precision by any decoder share with the exact mesh;
  - an image (.png): the MD5 of each of its R, G and B planes;
  - raw video (.yuv named "..._<W>x<H>_<format>.yuv", as v3c decode --video writes it, the
    format FFmpeg's: yuv420p, yuv420p10le, yuv444p, gray, ...): per picture, the MD5 of each
    plane as the conformance picture logs hash it.

Options:
  --digits N                 the significant digits of the rounded hash (default 6)
  --format text|json         output format (default text)
  -o, --output OUT           write to OUT instead of standard output
  -h, --help                 this help

Exit codes: 0 ok, 1 usage, 2 a file cannot be read or is not a mesh, image or raw video.
)";

}  // namespace

int hash_command(const std::vector<std::string>& argv) {
  int exit = kOk;
  const auto command_line = read_command_line(argv,
                                              {.name = "hash",
                                               .help = kHashHelp,
                                               .with_value = {"--digits", "--format", "--output"},
                                               .switches = {},
                                               .inputs = 0,
                                               .required = {},
                                               .usage = "one or more mesh or image files"},
                                              exit);
  if (!command_line) return exit;
  const Args& args = *command_line;
  const auto format = format_option(args, {"text", "json"});
  if (!format) return kUsage;
  std::optional<uint64_t> digits = 6;
  if (!number_option(args, "--digits", 1, 17, digits)) return kUsage;
  Output out;
  if (const int e = out.open(args.value("--output"), false, {}); e != kOk) return e;
  nlohmann::ordered_json all = nlohmann::ordered_json::array();
  int code = kOk;
  for (const std::string& name : args.positional()) {
    const fs::path path(name);
    std::string ext = path.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    nlohmann::ordered_json j;
    std::error_code size_error;
    const uintmax_t size = fs::file_size(path, size_error);
    j["file"] = {{"name", name}, {"size", size_error ? 0 : size}};
    Status st;
    if (ext == ".png") {
      conformance::DecodedTexture texture;
      conformance::texture_hashes(path, texture);
      if (texture.error.empty()) {
        j["width"] = texture.width;
        j["height"] = texture.height;
        j["planes"] = texture.planes;
      } else {
        st = Status(Error{texture.error, "", 0});
      }
    } else if (decoder::is_mesh_file_name(name)) {
      InputFile file;
      if (!open_input(name, file)) {
        code = kIo;
        continue;
      }
      decoder::Mesh mesh;
      st = decoder::read_mesh_file(name, file.data(), mesh);
      if (st.ok()) {
        j["vertices"] = mesh.positions.size();
        j["triangles"] = mesh.triangles.size();
        j["md5"] = decoder::conformance_md5(mesh);
        j[fmt::format("rounded{}", *digits)] = decoder::rounded_md5(mesh, int(*digits));
      }
    } else if (const auto layout = video::raw_video_layout(path.filename().string())) {
      std::vector<video::RawPictureHashes> pictures;
      st = video::raw_video_hashes(name, *layout, pictures);
      if (st.ok()) {
        j["width"] = layout->width;
        j["height"] = layout->height;
        j["format"] = layout->format;
        j["pictures"] = nlohmann::ordered_json::array();
        for (const video::RawPictureHashes& p : pictures) j["pictures"].push_back(p.planes);
      }
    } else {
      st = Status(
          Error{"not a mesh (.ply, .obj), image (.png) or raw video (_<W>x<H>_<format>.yuv) file",
                "", 0});
    }
    if (!st.ok()) {
      print_error(name + ": " + st.error().message);
      code = kIo;
      continue;
    }
    all.push_back(j);
  }
  if (*format == "json") {
    fmt::print(out.file(), "{}\n", all.dump(2));
  } else {
    for (const auto& j : all) {
      if (j.contains("pictures")) {
        fmt::print(out.file(), "{}: {}x{} {}, {} pictures\n", j["file"]["name"].get<std::string>(),
                   j["width"].get<uint32_t>(), j["height"].get<uint32_t>(),
                   j["format"].get<std::string>(), j["pictures"].size());
        for (size_t k = 0; k < j["pictures"].size(); ++k) {
          std::string line = fmt::format("  {}:", k);
          for (size_t c = 0; c < j["pictures"][k].size(); ++c)
            line += fmt::format(" {} {}", "YUV"[c], j["pictures"][k][c].get<std::string>());
          fmt::print(out.file(), "{}\n", line);
        }
      } else if (j.contains("planes")) {
        fmt::print(out.file(), "{}: {}x{}, R {} G {} B {}\n", j["file"]["name"].get<std::string>(),
                   j["width"].get<uint32_t>(), j["height"].get<uint32_t>(),
                   j["planes"][0].get<std::string>(), j["planes"][1].get<std::string>(),
                   j["planes"][2].get<std::string>());
      } else {
        const std::string rounded = fmt::format("rounded{}", *digits);
        fmt::print(out.file(), "{}: {} vertices, {} triangles, md5 {} {} {}\n",
                   j["file"]["name"].get<std::string>(), j["vertices"].get<size_t>(),
                   j["triangles"].get<size_t>(), j["md5"].get<std::string>(), rounded,
                   j[rounded].get<std::string>());
      }
    }
  }
  if (!out.commit()) return kIo;
  return code;
}

}  // namespace v3c::cli
