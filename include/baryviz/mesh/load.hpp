#pragma once
// Reading meshes from files: Wavefront OBJ, OFF and PLY.
//
// Every reader returns a validated Mesh (mesh/mesh.hpp): polygons fan-triangulated as (0,k,k+1),
// vertex indices by *position* (seams in OBJ files split normals and texture coordinates, never
// positions), per-corner normals and texture coordinates kept where the file has them for every
// corner (else left empty). Anything wrong with the file throws InputError with a one-line message
// naming the file and, for text formats, the line: "bunny.obj:12: vertex index 40 out of range
// (file has 31 vertices)". Missing files, unknown extensions, malformed lines, indices out of range,
// NaN or infinite coordinates, faces that repeat a vertex and files without faces are all errors;
// unreferenced vertices, zero-area faces and non-manifold geometry are not (see mesh/topology.hpp).
//
// Formats:
//  - .obj: a line-by-line parse of our own (positions, faces and their corners' indices, with
//    the line numbers tinyobjloader cannot give) and tinyobjloader for the values of the `vn` and
//    `vt` lines, which are all it is given (so materials, groups and its `t` tags are ignored);
//    its arrays are only indexed after their sizes are checked against our counts.
//  - .off: OFF / COFF / NOFF / CNOFF / STOFF headers; colours and extra columns are ignored.
//  - .ply: ASCII and binary little-endian (binary big-endian is refused with a message); the
//    `vertex` element's x, y, z (and nx, ny, nz where all three are present) and the `face`
//    element's `vertex_indices` (or `vertex_index`) list; every other element and property is
//    skipped. No Debian package offers a maintained PLY reader, hence this small one.
//
// Lines end at "\r\n", "\n" or a lone "\r" in every format. Tokens are separated by spaces and
// tabs, in OFF and PLY also by '\v' and '\f'; an OBJ file holding '\v', '\f' or a NUL byte is
// refused with its line (tinyobjloader would read such a line differently from our check).
// Bytes of the file quoted in a message are shown printable (\xNN) and cut short, so every
// message is one printable line.
//
// Limits (LoadLimits, below): a small or hostile file can only cause work and memory in
// proportion to its size, and never more than these caps. Each is checked before the memory it
// guards is allocated, and exceeding one throws InputError naming the file (and line), the
// limit, the LoadLimits field that raises it and the CLI's flag (max_vertices: --max-vertices).
//  - max_file_bytes        2 GiB (2147483648): a larger file is refused before it is read; a
//                          path that is a directory or not a regular file (a FIFO, a device)
//                          is refused too.
//  - max_vertices          100,000,000: vertices declared (OFF, PLY) or read (OBJ `v` lines).
//  - max_faces             100,000,000: faces (polygons) declared (OFF, PLY) or read (OBJ).
//  - max_triangles         200,000,000: triangles after fan triangulation.
//  - max_polygon_vertices  1,048,576: the vertices of one face (the repeated-vertex check is
//                          O(n log n), so a face this large loads in well under a second).
//  - PLY bytes per item (not adjustable): each declared element item costs at least one byte of
//    the body, or, in a binary file, the sum of its fixed-size properties' bytes (a list
//    counts its length field), and in an ASCII file one byte per value; a header whose elements
//    cannot fit in the bytes after it is refused before any item is read. OFF vertex and face
//    lines and OBJ lines are read one by one, so their work is bounded by the file's size.
#include "baryviz/mesh/mesh.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace baryviz {

struct LoadLimits {
    std::uint64_t max_file_bytes = std::uint64_t{2} << 30;
    std::size_t max_vertices = 100'000'000;
    std::size_t max_faces = 100'000'000;
    std::size_t max_triangles = 200'000'000;
    std::size_t max_polygon_vertices = std::size_t{1} << 20;
};

struct LoadOptions {
    // Merge vertices whose positions are bitwise identical (see mesh/weld.hpp). Faces that
    // collapse as a result are dropped. Off by default: the file's vertex numbering is kept.
    bool weld = false;
    // Caps on what a file may make the reader do (see "Limits" above).
    LoadLimits limits{};
};

// Dispatches on the extension (case-insensitive): .obj, .off, .ply.
Mesh load_mesh(const std::string& path, const LoadOptions& options = {});

Mesh load_obj(const std::string& path, const LoadLimits& limits = {});
Mesh load_off(const std::string& path, const LoadLimits& limits = {});
Mesh load_ply(const std::string& path, const LoadLimits& limits = {});

// The diffuse texture an OBJ file's material names (mode texture): the material in effect at the
// file's first face (its last `usemtl` before it), looked up in the `mtllib` files in their
// order (each relative to the OBJ file's directory unless absolute), read with tinyobjloader's
// MTL parser (its `map_Kd` with the options it knows, -s, -o, -bm, ..., removed); the map's path
// is returned relative to the .mtl file's directory (unless absolute). Only that one texture:
// faces under other materials are drawn with it too.
// None (nullopt) when the first face has no material, the file names no material library, or the
// material has no map_Kd. InputError (one line, naming the OBJ file and line) when a material
// library cannot be read (missing, too large: max_file_bytes) or none of them defines the
// material. Whether the map itself can be read is the caller's to find out (it names the path).
std::optional<std::string> obj_diffuse_map(const std::string& obj_path, const LoadLimits& limits = {});

// The extensions load_mesh understands, for help texts: ".obj, .off, .ply".
const char* supported_mesh_extensions();

}  // namespace baryviz
