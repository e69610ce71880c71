#pragma once
// Welding: merging vertices that sit at bitwise-identical positions.
//
// Files that split vertices at seams (some OBJ exporters duplicate the position too) otherwise
// show false boundaries and wrong curvature along the seam. Welding is exact: only positions
// whose three coordinates compare equal (so 0.0 and -0.0 merge) are merged; no tolerance.
#include "baryviz/mesh/mesh.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace baryviz {

struct WeldResult {
    std::size_t merged_vertices = 0;   // vertices removed because an earlier one had their position
    std::size_t dropped_faces = 0;     // triangles that repeated a vertex after merging, removed
    // old vertex index -> new vertex index
    std::vector<std::uint32_t> old_to_new;
};

// Keeps the first vertex of each position (the survivors keep their relative order), remaps
// the triangles and drops the ones that collapse (with their per-corner data). Linear time.
WeldResult weld_vertices(Mesh& mesh);

// How many vertices have the same position as an earlier vertex (what weld would remove).
std::size_t count_duplicate_positions(const Mesh& mesh);

}  // namespace baryviz
