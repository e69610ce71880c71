// Marching tetrahedra, Newton projection and tangential relaxation (see shape_implicit.hpp).
#include "shape_implicit.hpp"

#include "baryviz/mesh/topology.hpp"
#include "baryviz/util/parallel_for.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

namespace baryviz::implicit_surface {
namespace {

using I3 = std::array<std::int64_t, 3>;

I3 sub(const I3& a, const I3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
I3 cross(const I3& a, const I3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
std::int64_t dot(const I3& a, const I3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The six tetrahedra of the Kuhn subdivision of the unit cube: for each permutation (a, b, c) of
// the axes, the path 000 → e_a → e_a + e_b → 111. Corners are bit masks x | y<<1 | z<<2.
constexpr int kTetrahedra[6][4] = {
    {0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7},
};

class Extractor {
public:
    Extractor(Field field, const Grid& grid) : field_(field), grid_(grid) {
        nx_ = grid.cells[0] + 1;
        ny_ = grid.cells[1] + 1;
        nz_ = grid.cells[2] + 1;
        values_.resize(static_cast<std::size_t>(nx_) * ny_ * nz_);
        for (int l = 0; l < nz_; ++l) {
            for (int j = 0; j < ny_; ++j) {
                for (int i = 0; i < nx_; ++i) values_[id(i, j, l)] = field_(point(i, j, l)).value;
            }
        }
    }

    Mesh run() {
        for (int l = 0; l + 1 < nz_; ++l) {
            for (int j = 0; j + 1 < ny_; ++j) {
                for (int i = 0; i + 1 < nx_; ++i) cube(i, j, l);
            }
        }
        return std::move(mesh_);
    }

private:
    std::uint32_t id(int i, int j, int l) const {
        return static_cast<std::uint32_t>((static_cast<std::size_t>(l) * ny_ + j) * nx_ + i);
    }
    glm::dvec3 point(int i, int j, int l) const {
        return grid_.origin + grid_.spacing * glm::dvec3(i, j, l);
    }

    struct Corner {
        std::uint32_t id;
        I3 doubled;  // twice the integer grid coordinates (so edge midpoints stay integers)
        bool inside;
    };

    void cube(int i, int j, int l) {
        Corner c[8];
        for (int b = 0; b < 8; ++b) {
            const int ci = i + (b & 1), cj = j + ((b >> 1) & 1), cl = l + ((b >> 2) & 1);
            c[b].id = id(ci, cj, cl);
            c[b].doubled = {2 * ci, 2 * cj, 2 * cl};
            c[b].inside = values_[c[b].id] < 0.0;
        }
        for (const auto& tet : kTetrahedra) {
            const Corner* in[4];
            const Corner* out[4];
            int n_in = 0, n_out = 0;
            for (int k : tet) {
                if (c[k].inside) in[n_in++] = &c[k];
                else out[n_out++] = &c[k];
            }
            if (n_in == 0 || n_out == 0) continue;
            if (n_in == 1) {
                triangle({in[0], out[0]}, {in[0], out[1]}, {in[0], out[2]}, in[0], out[0]);
            } else if (n_out == 1) {
                triangle({in[0], out[0]}, {in[1], out[0]}, {in[2], out[0]}, in[0], out[0]);
            } else {
                // The quad (i0,o0) (i0,o1) (i1,o1) (i1,o0): consecutive crossings share a corner.
                const EdgeRef q0{in[0], out[0]}, q1{in[0], out[1]}, q2{in[1], out[1]}, q3{in[1], out[0]};
                triangle(q0, q1, q2, in[0], out[0]);
                triangle(q0, q2, q3, in[0], out[0]);
            }
        }
    }

    struct EdgeRef {
        const Corner* a;
        const Corner* b;
    };

    // Emits the triangle through the crossings on three tetrahedron edges, wound so that its
    // normal points from `inside` to `outside` (both corners of the same tetrahedron). The sign is
    // taken from the triangle through the edge midpoints, in exact integer arithmetic: as every
    // crossing moves along its own edge the triangle never degenerates, so the sign is the same.
    void triangle(EdgeRef e0, EdgeRef e1, EdgeRef e2, const Corner* inside, const Corner* outside) {
        auto mid = [](const EdgeRef& e) {
            return I3{e.a->doubled[0] + e.b->doubled[0], e.a->doubled[1] + e.b->doubled[1],
                      e.a->doubled[2] + e.b->doubled[2]};
        };
        const I3 m0 = mid(e0), m1 = mid(e1), m2 = mid(e2);
        const std::int64_t side = dot(cross(sub(m1, m0), sub(m2, m0)), sub(outside->doubled, inside->doubled));
        const std::uint32_t v0 = crossing(e0), v1 = crossing(e1), v2 = crossing(e2);
        if (side > 0) mesh_.triangles.push_back({v0, v1, v2});
        else mesh_.triangles.push_back({v0, v2, v1});
    }

    // The mesh vertex on grid edge (a, b), created on first use. Computed from the edge's
    // lower-numbered end so that every tetrahedron sharing the edge gets the same bits.
    std::uint32_t crossing(const EdgeRef& e) {
        const Corner* lo = e.a->id < e.b->id ? e.a : e.b;
        const Corner* hi = e.a->id < e.b->id ? e.b : e.a;
        const std::uint64_t key = (static_cast<std::uint64_t>(lo->id) << 32) | hi->id;
        const auto [it, inserted] = edge_vertex_.emplace(key, static_cast<std::uint32_t>(mesh_.positions.size()));
        if (inserted) {
            const double f_lo = values_[lo->id], f_hi = values_[hi->id];
            // Linear interpolation, kept off the grid points so that crossings on edges that share
            // a grid point never coincide (Newton projection moves them onto the surface anyway).
            const double t = std::clamp(f_lo / (f_lo - f_hi), 0.02, 0.98);
            auto at = [&](const Corner* c) {
                return grid_.origin + grid_.spacing * glm::dvec3(c->doubled[0] / 2, c->doubled[1] / 2, c->doubled[2] / 2);
            };
            const glm::dvec3 p_lo = at(lo), p_hi = at(hi);
            mesh_.positions.push_back(p_lo + t * (p_hi - p_lo));
        }
        return it->second;
    }

    Field field_;
    Grid grid_;
    int nx_ = 0, ny_ = 0, nz_ = 0;
    std::vector<double> values_;
    std::unordered_map<std::uint64_t, std::uint32_t> edge_vertex_;  // lookups only: order-free
    Mesh mesh_;
};

glm::dvec3 newton(glm::dvec3 p, Field field, int steps) {
    for (int s = 0; s < steps; ++s) {
        const FieldValue f = field(p);
        const double g2 = glm::dot(f.gradient, f.gradient);
        if (!(g2 > 0.0)) break;
        p -= (f.value / g2) * f.gradient;
    }
    return p;
}

}  // namespace

Mesh polygonize_marching_tetrahedra(Field field, const Grid& grid) { return Extractor(field, grid).run(); }

void project_onto_surface(Mesh& mesh, Field field, int newton_steps) {
    for (auto& p : mesh.positions) p = newton(p, field, newton_steps);
}

void relax_on_surface(Mesh& mesh, Field field, int iterations, int newton_steps, int threads) {
    const MeshTopology topology = build_topology(mesh, threads);
    std::vector<glm::dvec3> next(mesh.positions.size());
    const auto n = static_cast<long long>(mesh.positions.size());
    // Small meshes on one thread: starting a team costs more than the loop.
    const int team = n > 50000 ? threads : 1;
    for (int it = 0; it < iterations; ++it) {
        // Jacobi: every vertex reads the previous positions and writes only its own, so the
        // result does not depend on the thread count.
        parallel_for(team, n, [&](long long i) {
            const auto v = static_cast<std::uint32_t>(i);
            const glm::dvec3 p = mesh.positions[v];
            glm::dvec3 sum(0.0);
            const auto edges = topology.edges_of_vertex(v);
            for (auto e : edges) {
                const auto& edge = topology.edges[e];
                sum += mesh.positions[edge[0] == v ? edge[1] : edge[0]];
            }
            const glm::dvec3 step = sum / static_cast<double>(edges.size()) - p;
            const glm::dvec3 g = field(p).gradient;
            const double g2 = glm::dot(g, g);
            const glm::dvec3 tangential = g2 > 0.0 ? step - (glm::dot(step, g) / g2) * g : step;
            next[v] = newton(p + tangential, field, newton_steps);
        });
        mesh.positions.swap(next);
    }
}

namespace {

// Directed edges a → b (as some face winds them) and their face, listed at a. On a closed,
// consistently oriented manifold every directed edge a → b has its opposite b → a in the
// neighbouring face. Lists are short (the valence), so lookups are a scan.
class DirectedEdges {
public:
    explicit DirectedEdges(const Mesh& mesh) : out_(mesh.positions.size()) {
        for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
            const auto& t = mesh.triangles[f];
            for (int i = 0; i < 3; ++i) set(t[i], t[(i + 1) % 3], f);
        }
    }
    // The face winding a → b, or -1.
    std::int64_t face(std::uint32_t a, std::uint32_t b) const {
        for (const auto& [to, f] : out_[a]) {
            if (to == b) return f;
        }
        return -1;
    }
    void set(std::uint32_t a, std::uint32_t b, std::uint32_t f) {
        for (auto& entry : out_[a]) {
            if (entry.first == b) {
                entry.second = f;
                return;
            }
        }
        out_[a].push_back({b, f});
    }
    void erase(std::uint32_t a, std::uint32_t b) {
        auto& list = out_[a];
        for (std::size_t i = 0; i < list.size(); ++i) {
            if (list[i].first == b) {
                list.erase(list.begin() + static_cast<std::ptrdiff_t>(i));
                return;
            }
        }
    }
    int valence(std::uint32_t v) const { return static_cast<int>(out_[v].size()); }  // closed meshes

private:
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> out_;
};

}  // namespace

int flip_towards_valence_six(Mesh& mesh, int max_sweeps) {
    DirectedEdges edges(mesh);
    auto deviation = [](int x) { return (x - 6) * (x - 6); };
    int total = 0;
    for (int sweep = 0; sweep < max_sweeps; ++sweep) {
        int flips = 0;
        for (std::uint32_t f1 = 0; f1 < mesh.triangles.size(); ++f1) {
            for (int i = 0; i < 3; ++i) {
                const Triangle t1 = mesh.triangles[f1];
                const std::uint32_t a = t1[i], b = t1[(i + 1) % 3], c = t1[(i + 2) % 3];
                if (a > b) continue;  // each edge once, from the face that winds it upwards
                const std::int64_t opposite = edges.face(b, a);
                if (opposite < 0) continue;  // boundary
                const auto f2 = static_cast<std::uint32_t>(opposite);
                const Triangle& t2 = mesh.triangles[f2];
                const std::uint32_t d = t2[0] != a && t2[0] != b ? t2[0] : (t2[1] != a && t2[1] != b ? t2[1] : t2[2]);
                if (c == d || edges.face(c, d) >= 0 || edges.face(d, c) >= 0) continue;
                const int va = edges.valence(a), vb = edges.valence(b), vc = edges.valence(c), vd = edges.valence(d);
                const int now = deviation(va) + deviation(vb) + deviation(vc) + deviation(vd);
                const int then = deviation(va - 1) + deviation(vb - 1) + deviation(vc + 1) + deviation(vd + 1);
                if (then >= now) continue;
                const auto& P = mesh.positions;
                // The new faces (c, a, d) and (d, b, c) must face the way the old pair did.
                const glm::dvec3 before = glm::cross(P[b] - P[a], P[c] - P[a]) + glm::cross(P[a] - P[b], P[d] - P[b]);
                const glm::dvec3 n1 = glm::cross(P[a] - P[c], P[d] - P[c]), n2 = glm::cross(P[b] - P[d], P[c] - P[d]);
                if (!(glm::dot(n1, before) > 0.0 && glm::dot(n2, before) > 0.0)) continue;
                // Before: f1 = a→b→c→a, f2 = b→a→d→b. After: f1 = c→a→d→c, f2 = d→b→c→d.
                mesh.triangles[f1] = {c, a, d};
                mesh.triangles[f2] = {d, b, c};
                edges.erase(a, b);
                edges.erase(b, a);
                edges.set(a, d, f1);
                edges.set(d, c, f1);
                edges.set(b, c, f2);
                edges.set(c, d, f2);
                ++flips;
                break;  // f1 has changed: go on with the next face
            }
        }
        total += flips;
        if (flips == 0) break;
    }
    return total;
}

}  // namespace baryviz::implicit_surface
