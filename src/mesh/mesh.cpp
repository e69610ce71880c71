#include "baryviz/mesh/mesh.hpp"

#include "baryviz/util/error.hpp"
#include "baryviz/util/message.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

namespace baryviz {

double BoundingBox::diagonal() const { return empty ? 0.0 : glm::length(max - min); }

BoundingBox bounding_box(const Mesh& mesh) {
    BoundingBox box;
    for (const auto& p : mesh.positions) {
        if (box.empty) {
            box.min = box.max = p;
            box.empty = false;
            continue;
        }
        box.min = glm::min(box.min, p);
        box.max = glm::max(box.max, p);
    }
    return box;
}

void validate_mesh(const Mesh& mesh) {
    const std::string name = mesh.source.empty() ? std::string("mesh") : printable(mesh.source, 4096);
    if (mesh.triangles.empty()) throw InputError(name + ": mesh has no faces");
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const auto& p = mesh.positions[v];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            throw InputError(name + ": vertex " + std::to_string(v) + " has a non-finite coordinate");
        }
    }
    const auto n = mesh.positions.size();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        for (auto i : tri) {
            if (i >= n) {
                throw InputError(name + ": face " + std::to_string(t) + " has vertex index " + std::to_string(i) +
                                 " out of range (mesh has " + std::to_string(n) + " vertices)");
            }
        }
        if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) {
            throw InputError(name + ": face " + std::to_string(t) + " repeats a vertex");
        }
    }
    const auto corners = 3 * mesh.triangles.size();
    if (!mesh.corner_normals.empty() && mesh.corner_normals.size() != corners) {
        throw InputError(name + ": per-corner normals do not match the face count");
    }
    if (!mesh.corner_uvs.empty() && mesh.corner_uvs.size() != corners) {
        throw InputError(name + ": per-corner texture coordinates do not match the face count");
    }
}

double signed_volume(const Mesh& mesh) {
    double volume = 0.0;
    for (const auto& t : mesh.triangles) {
        const auto& a = mesh.positions[t[0]];
        const auto& b = mesh.positions[t[1]];
        const auto& c = mesh.positions[t[2]];
        volume += glm::dot(a, glm::cross(b, c));
    }
    return volume / 6.0;
}

void flip_orientation(Mesh& mesh) {
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
        if (!mesh.corner_normals.empty()) std::swap(mesh.corner_normals[3 * t + 1], mesh.corner_normals[3 * t + 2]);
        if (!mesh.corner_uvs.empty()) std::swap(mesh.corner_uvs[3 * t + 1], mesh.corner_uvs[3 * t + 2]);
    }
}

}  // namespace baryviz
