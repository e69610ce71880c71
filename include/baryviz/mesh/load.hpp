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
//  - .obj: parsed with tinyobjloader (materials ignored: `mtllib` is never opened), after a
//    line-by-line check of our own that gives the line numbers tinyobjloader cannot.
//  - .off: OFF / COFF / NOFF / CNOFF / STOFF headers; colours and extra columns are ignored.
//  - .ply: ASCII and binary little-endian (binary big-endian is refused with a message); the
//    `vertex` element's x, y, z (and nx, ny, nz where all three are present) and the `face`
//    element's `vertex_indices` (or `vertex_index`) list; every other element and property is
//    skipped. No Debian package offers a maintained PLY reader, hence this small one.
#include "baryviz/mesh/mesh.hpp"

#include <string>

namespace baryviz {

struct LoadOptions {
    // Merge vertices whose positions are bitwise identical (see mesh/weld.hpp). Faces that
    // collapse as a result are dropped. Off by default: the file's vertex numbering is kept.
    bool weld = false;
};

// Dispatches on the extension (case-insensitive): .obj, .off, .ply.
Mesh load_mesh(const std::string& path, const LoadOptions& options = {});

Mesh load_obj(const std::string& path);
Mesh load_off(const std::string& path);
Mesh load_ply(const std::string& path);

// The extensions load_mesh understands, for help texts: ".obj, .off, .ply".
const char* supported_mesh_extensions();

}  // namespace baryviz
