// Meshes as files: OBJ in the reference decoder's layout and number format, and binary PLY with
// the exact doubles.
#pragma once

#include <string>

#include "v3c/decoder/mesh/mesh.hpp"

namespace v3c::decoder {

struct ObjOptions {
  std::string material_library;  // an "mtllib" line first, when not empty
  int precision = 6;             // significant digits of every value (%g's 6 by default)
};

// "v x y z" a position, "vt u v" a texture coordinate, "vn x y z" a normal, then "f a/b c/d e/f"
// a triangle (one-based; "f a b c" without texture coordinates): the lines and order of the V-DMC
// test model's OBJ files, every value printed as C++ streams print a double by default (6
// significant digits, as printf's %g; `precision` others), so that a decoder with the model's
// doubles writes the model's files byte for byte.
std::string obj_text(const Mesh& mesh, const ObjOptions& options = {});

struct PlyOptions {
  std::string texture_file;  // a "comment TextureFile" line, as the model writes, when not empty
};

// Binary little-endian PLY with every double as it is held: an element vertex of double x, y,
// z (and nx, ny, nz where the mesh has a normal a position), and an element face of "list uchar
// int vertex_indices". Where the mesh has texture
// coordinates, each face also has "list uchar double texcoord" (the 6 values of its corners, the
// layout of the model's exact PLY files, which mesh viewers read) and "list uchar int
// texcoord_indices", and an element texcoord (double u, v) follows: the texture coordinates as
// the mesh holds them, in their order, so that the file gives back the conformance hash's arrays
// exactly (per-corner values alone do not say how the model numbered them).
std::string ply_bytes(const Mesh& mesh, const PlyOptions& options = {});

}  // namespace v3c::decoder
