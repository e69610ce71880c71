// Shapes from a parameter grid: uvsphere, torus, cylinder, saddle. Grid vertex (i, j) sits at
// p(u_i, v_j); each grid cell (i, j)-(i+1, j+1) becomes the triangles (a, b, c) and (a, c, d) with
// a = (i, j), b = (i+1, j), c = (i+1, j+1), d = (i, j+1). They wind counter-clockwise seen from
// the side ∂p/∂u × ∂p/∂v points to, which each parameterization below makes the outside.
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/util/repro_math.hpp"

#include <cmath>
#include <functional>
#include <numbers>

namespace baryviz {
namespace {

// nu × nv cells; a periodic direction reuses its first column/row instead of a seam copy.
Mesh grid_surface(int nu, int nv, bool periodic_u, bool periodic_v,
                  const std::function<glm::dvec3(int, int)>& point) {
    Mesh m;
    const int cols = periodic_u ? nu : nu + 1;
    const int rows = periodic_v ? nv : nv + 1;
    m.positions.reserve(static_cast<std::size_t>(cols) * rows);
    for (int j = 0; j < rows; ++j) {
        for (int i = 0; i < cols; ++i) m.positions.push_back(point(i, j));
    }
    auto id = [&](int i, int j) {
        if (periodic_u) i %= nu;
        if (periodic_v) j %= nv;
        return static_cast<std::uint32_t>(j * cols + i);
    };
    m.triangles.reserve(2 * static_cast<std::size_t>(nu) * nv);
    m.corner_uvs.reserve(6 * static_cast<std::size_t>(nu) * nv);
    // Texture coordinates per corner: grid point (i, j) at (i / nu, j / nv), so the whole grid
    // covers [0, 1]^2 once; a periodic direction's last cell ends at 1, not at its first column's 0.
    auto uv = [&](int i, int j) { return glm::dvec2(static_cast<double>(i) / nu, static_cast<double>(j) / nv); };
    for (int j = 0; j < nv; ++j) {
        for (int i = 0; i < nu; ++i) {
            const auto a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            m.triangles.push_back({a, b, c});
            m.triangles.push_back({a, c, d});
            m.corner_uvs.insert(m.corner_uvs.end(), {uv(i, j), uv(i + 1, j), uv(i + 1, j + 1)});
            m.corner_uvs.insert(m.corner_uvs.end(), {uv(i, j), uv(i + 1, j + 1), uv(i, j + 1)});
        }
    }
    return m;
}

constexpr double kPi = std::numbers::pi;
// Sines and cosines below are repro:: ones (util/repro_math.hpp): the vertices are the same bits
// on every CPU and libm.

}  // namespace

Mesh make_uv_sphere(int stacks, int slices) {
    // θ from the north pole (+z), φ around z: p = (sinθ cosφ, sinθ sinφ, cosθ);
    // ∂p/∂θ × ∂p/∂φ points outwards, so θ plays u and φ plays v below.
    Mesh m;
    m.positions.push_back({0.0, 0.0, 1.0});
    for (int i = 1; i < stacks; ++i) {
        const double theta = kPi * i / stacks;
        for (int j = 0; j < slices; ++j) {
            const double phi = 2.0 * kPi * j / slices;
            m.positions.push_back({repro::sin(theta) * repro::cos(phi), repro::sin(theta) * repro::sin(phi), repro::cos(theta)});
        }
    }
    const auto south = static_cast<std::uint32_t>(m.positions.size());
    m.positions.push_back({0.0, 0.0, -1.0});
    auto ring = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * slices + (j % slices)); };
    // Texture coordinates per corner: (φ / 2π, 1 − θ / π) = (j / slices, 1 − i / stacks), so v = 1
    // at the north pole; a pole corner takes the u of its triangle's middle, (j + ½) / slices.
    auto uv = [&](int i, int j) {
        return glm::dvec2(static_cast<double>(j) / slices, 1.0 - static_cast<double>(i) / stacks);
    };
    auto pole_uv = [&](int i, int j) { return glm::dvec2((j + 0.5) / slices, 1.0 - static_cast<double>(i) / stacks); };
    for (int j = 0; j < slices; ++j) {
        m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
        m.corner_uvs.insert(m.corner_uvs.end(), {pole_uv(0, j), uv(1, j), uv(1, j + 1)});
    }
    for (int i = 1; i + 1 < stacks; ++i) {
        for (int j = 0; j < slices; ++j) {
            const auto a = ring(i, j), b = ring(i + 1, j), c = ring(i + 1, j + 1), d = ring(i, j + 1);
            m.triangles.push_back({a, b, c});
            m.triangles.push_back({a, c, d});
            m.corner_uvs.insert(m.corner_uvs.end(), {uv(i, j), uv(i + 1, j), uv(i + 1, j + 1)});
            m.corner_uvs.insert(m.corner_uvs.end(), {uv(i, j), uv(i + 1, j + 1), uv(i, j + 1)});
        }
    }
    for (int j = 0; j < slices; ++j) {
        m.triangles.push_back({ring(stacks - 1, j), south, ring(stacks - 1, j + 1)});
        m.corner_uvs.insert(m.corner_uvs.end(), {uv(stacks - 1, j), pole_uv(stacks, j), uv(stacks - 1, j + 1)});
    }
    m.source = "uvsphere:" + std::to_string(stacks) + "," + std::to_string(slices);
    return m;
}

Mesh make_torus(double R, double r, int U, int V) {
    // p(u, v) = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v); ∂p/∂u × ∂p/∂v is outward.
    Mesh m = grid_surface(U, V, true, true, [&](int i, int j) {
        const double u = 2.0 * kPi * i / U, v = 2.0 * kPi * j / V;
        const double w = R + r * repro::cos(v);
        return glm::dvec3{w * repro::cos(u), w * repro::sin(u), r * repro::sin(v)};
    });
    m.source = "torus";
    return m;
}

Mesh make_cylinder(double radius, double height, int segments, int rings) {
    // p(u, z) = (r cos u, r sin u, z), z from −h/2 to h/2; ∂p/∂u × ∂p/∂z points away from the axis.
    Mesh m = grid_surface(segments, rings, true, false, [&](int i, int j) {
        const double u = 2.0 * kPi * i / segments;
        return glm::dvec3{radius * repro::cos(u), radius * repro::sin(u), height * (static_cast<double>(j) / rings - 0.5)};
    });
    m.source = "cylinder";
    return m;
}

Mesh make_saddle(int n, double c) {
    // z = c (x² − y²) / 2 over [−1, 1]²; ∂p/∂x × ∂p/∂y has a positive z component (the front).
    Mesh m = grid_surface(n, n, false, false, [&](int i, int j) {
        const double x = -1.0 + 2.0 * i / n, y = -1.0 + 2.0 * j / n;
        return glm::dvec3{x, y, 0.5 * c * (x * x - y * y)};
    });
    m.source = "saddle";
    return m;
}

}  // namespace baryviz
