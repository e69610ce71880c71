#include "baryviz/mesh/weld.hpp"

#include <cstring>
#include <unordered_map>

namespace baryviz {
namespace {

struct PositionKey {
    std::uint64_t bits[3];
    bool operator==(const PositionKey& o) const {
        return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
    }
};

struct PositionHash {
    std::size_t operator()(const PositionKey& k) const {
        std::uint64_t h = 1469598103934665603ull;
        for (auto b : k.bits) {
            h ^= b + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
        }
        return static_cast<std::size_t>(h);
    }
};

PositionKey key_of(const glm::dvec3& p) {
    PositionKey k{};
    for (int i = 0; i < 3; ++i) {
        const double c = p[i] == 0.0 ? 0.0 : p[i];  // -0.0 and 0.0 weld
        std::memcpy(&k.bits[i], &c, sizeof c);
    }
    return k;
}

// first[v] = the first vertex with v's position. Lookups only, in index order, so the result does
// not depend on the hash table's iteration order.
std::vector<std::uint32_t> first_occurrence(const Mesh& mesh) {
    std::unordered_map<PositionKey, std::uint32_t, PositionHash> seen;
    seen.reserve(mesh.positions.size());
    std::vector<std::uint32_t> first(mesh.positions.size());
    for (std::uint32_t v = 0; v < mesh.positions.size(); ++v) {
        first[v] = seen.emplace(key_of(mesh.positions[v]), v).first->second;
    }
    return first;
}

}  // namespace

std::size_t count_duplicate_positions(const Mesh& mesh) {
    const auto first = first_occurrence(mesh);
    std::size_t duplicates = 0;
    for (std::uint32_t v = 0; v < first.size(); ++v) duplicates += first[v] != v;
    return duplicates;
}

WeldResult weld_vertices(Mesh& mesh) {
    WeldResult result;
    const auto first = first_occurrence(mesh);
    result.old_to_new.resize(first.size());
    std::vector<glm::dvec3> positions;
    for (std::uint32_t v = 0; v < first.size(); ++v) {
        if (first[v] == v) {
            result.old_to_new[v] = static_cast<std::uint32_t>(positions.size());
            positions.push_back(mesh.positions[v]);
        } else {
            result.old_to_new[v] = result.old_to_new[first[v]];
            ++result.merged_vertices;
        }
    }
    mesh.positions = std::move(positions);
    std::size_t kept = 0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        Triangle tri = mesh.triangles[t];
        for (auto& v : tri) v = result.old_to_new[v];
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
            ++result.dropped_faces;
            continue;
        }
        mesh.triangles[kept] = tri;
        for (int c = 0; c < 3; ++c) {
            if (!mesh.corner_normals.empty()) mesh.corner_normals[3 * kept + c] = mesh.corner_normals[3 * t + c];
            if (!mesh.corner_uvs.empty()) mesh.corner_uvs[3 * kept + c] = mesh.corner_uvs[3 * t + c];
        }
        ++kept;
    }
    mesh.triangles.resize(kept);
    if (!mesh.corner_normals.empty()) mesh.corner_normals.resize(3 * kept);
    if (!mesh.corner_uvs.empty()) mesh.corner_uvs.resize(3 * kept);
    return result;
}

}  // namespace baryviz
