// cube: the boundary of a set of unit voxels, each exposed voxel face split into k×k quads (two
// triangles each). Positions come from integer lattice coordinates, so the copies a vertex gets
// from neighbouring faces are bitwise equal and welding them is exact. (genus2 is a smooth
// implicit surface now: shape_genus2.cpp.)
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/mesh/weld.hpp"

#include <array>
#include <set>
#include <tuple>

namespace baryviz {
namespace {

using Voxel = std::array<int, 3>;

Mesh voxel_surface(const std::set<Voxel>& voxels, int k) {
    // For each outward axis direction: the tangents (u, v) with u × v = the outward normal.
    struct Side {
        Voxel normal, u, v;
    };
    static const Side sides[6] = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}},
    };
    Mesh m;
    for (const auto& vox : voxels) {  // std::set: lexicographic, deterministic
        for (const auto& s : sides) {
            const Voxel next{vox[0] + s.normal[0], vox[1] + s.normal[1], vox[2] + s.normal[2]};
            if (voxels.count(next)) continue;
            // The face's corner where u and v start: the voxel's min corner, moved to the far side
            // along a positive normal, and to the far end of any negative tangent (none here).
            Voxel origin = vox;
            for (int a = 0; a < 3; ++a) origin[a] += s.normal[a] > 0 ? 1 : 0;
            const auto base = static_cast<std::uint32_t>(m.positions.size());
            for (int j = 0; j <= k; ++j) {
                for (int i = 0; i <= k; ++i) {
                    glm::dvec3 p;
                    for (int a = 0; a < 3; ++a) {
                        const int lattice = origin[a] * k + i * s.u[a] + j * s.v[a];
                        p[a] = static_cast<double>(lattice) / k;
                    }
                    m.positions.push_back(p);
                }
            }
            auto id = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (k + 1) + i); };
            for (int j = 0; j < k; ++j) {
                for (int i = 0; i < k; ++i) {
                    m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
                    m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
                }
            }
        }
    }
    weld_vertices(m);
    return m;
}

}  // namespace

Mesh make_cube(int n) {
    Mesh m = voxel_surface({{0, 0, 0}}, n);
    for (auto& p : m.positions) p = p * 2.0 - 1.0;  // [0,1]³ -> [−1,1]³, exact in binary
    m.source = "cube:" + std::to_string(n);
    return m;
}

}  // namespace baryviz
