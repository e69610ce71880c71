// Building MeshTopology (mesh/topology.hpp): edges by a bucket sort of the half-edges on their
// smaller vertex, then per-vertex passes. Every parallel loop writes only its own elements, so the
// result does not depend on the thread count.
#include "baryviz/mesh/topology.hpp"

#include "baryviz/util/parallel_for.hpp"

#include <algorithm>
#include <numeric>

namespace baryviz {
namespace {

// Exclusive prefix sum of counts into offsets (size n+1).
std::vector<std::uint32_t> offsets_from_counts(const std::vector<std::uint32_t>& counts) {
    std::vector<std::uint32_t> offsets(counts.size() + 1, 0);
    for (std::size_t i = 0; i < counts.size(); ++i) offsets[i + 1] = offsets[i] + counts[i];
    return offsets;
}

struct UnionFind {
    std::vector<std::uint32_t> parent;
    explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
    std::uint32_t find(std::uint32_t x) {
        while (parent[x] != x) {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        return x;
    }
    void unite(std::uint32_t a, std::uint32_t b) {
        a = find(a);
        b = find(b);
        if (a == b) return;
        if (a < b) std::swap(a, b);
        parent[a] = b;  // the smaller index becomes the root: deterministic
    }
};

}  // namespace

std::optional<long long> MeshTopology::genus() const {
    if (!is_manifold() || inconsistent_edge_count != 0) return std::nullopt;
    const long long twice = 2 * static_cast<long long>(component_count) -
                            static_cast<long long>(boundary_loops.size()) - euler_characteristic;
    if (twice < 0 || twice % 2 != 0) return std::nullopt;
    return twice / 2;
}

std::optional<std::uint32_t> MeshTopology::find_edge(std::uint32_t a, std::uint32_t b) const {
    if (a >= vertex_count || b >= vertex_count) return std::nullopt;
    const Edge key{std::min(a, b), std::max(a, b)};
    for (auto e : edges_of_vertex(a)) {
        if (edges[e] == key) return e;
    }
    return std::nullopt;
}

MeshTopology build_topology(const Mesh& mesh, int threads) {
    MeshTopology t;
    const std::size_t nv = mesh.positions.size();
    const std::size_t nf = mesh.triangles.size();
    t.vertex_count = nv;
    t.face_count = nf;
    const auto& tris = mesh.triangles;

    // Half-edge h = 3f + i is the edge opposite corner i, directed as face f traverses it:
    // from tris[f][(i+1)%3] to tris[f][(i+2)%3].
    auto from = [&](std::uint32_t h) { return tris[h / 3][(h % 3 + 1) % 3]; };
    auto to = [&](std::uint32_t h) { return tris[h / 3][(h % 3 + 2) % 3]; };
    auto lo = [&](std::uint32_t h) { return std::min(from(h), to(h)); };
    auto hi = [&](std::uint32_t h) { return std::max(from(h), to(h)); };
    const std::uint32_t nh = static_cast<std::uint32_t>(3 * nf);

    // 1. Bucket the half-edges by their smaller vertex (counting sort, stable in h).
    std::vector<std::uint32_t> counts(nv, 0);
    for (std::uint32_t h = 0; h < nh; ++h) ++counts[lo(h)];
    const auto bucket_offsets = offsets_from_counts(counts);
    std::vector<std::uint32_t> sorted(nh);
    {
        std::vector<std::uint32_t> cursor(bucket_offsets.begin(), bucket_offsets.end() - 1);
        for (std::uint32_t h = 0; h < nh; ++h) sorted[cursor[lo(h)]++] = h;
    }
    // 2. Within each bucket order by (larger vertex, h): buckets are as small as the valence.
    const long long nv_signed = static_cast<long long>(nv);
    parallel_for_dynamic(threads, nv_signed, 1024, [&](long long v) {
        std::sort(sorted.begin() + bucket_offsets[v], sorted.begin() + bucket_offsets[v + 1],
                  [&](std::uint32_t a, std::uint32_t b) {
                      const auto ha = hi(a), hb = hi(b);
                      return ha != hb ? ha < hb : a < b;
                  });
    });
    // 3. Unique edges in (min, max) order; edge -> faces in increasing face order.
    t.face_edges.assign(nf, {0, 0, 0});
    t.edge_face_offsets.push_back(0);
    t.edge_face_list.reserve(nh);
    for (std::uint32_t k = 0; k < nh;) {
        const std::uint32_t h0 = sorted[k];
        const Edge key{lo(h0), hi(h0)};
        const auto e = static_cast<std::uint32_t>(t.edges.size());
        t.edges.push_back(key);
        std::uint32_t j = k;
        for (; j < nh && lo(sorted[j]) == key[0] && hi(sorted[j]) == key[1]; ++j) {
            const auto h = sorted[j];
            t.face_edges[h / 3][h % 3] = e;
            t.edge_face_list.push_back(h / 3);
        }
        t.edge_face_offsets.push_back(static_cast<std::uint32_t>(t.edge_face_list.size()));
        // Orientation: two faces agree when they traverse the edge in opposite directions.
        const std::uint8_t n = static_cast<std::uint8_t>(std::min<std::uint32_t>(j - k, 3));
        t.edge_is_boundary.push_back(n == 1);
        t.edge_is_nonmanifold.push_back(n >= 3);
        t.edge_is_inconsistent.push_back(n == 2 && from(sorted[k]) == from(sorted[k + 1]));
        k = j;
    }
    const std::size_t ne = t.edges.size();

    // 4. Vertex -> faces (face order) and vertex -> edges (edge order).
    std::fill(counts.begin(), counts.end(), 0);
    for (const auto& tri : tris) for (auto v : tri) ++counts[v];
    t.vertex_face_offsets = offsets_from_counts(counts);
    t.vertex_face_list.resize(t.vertex_face_offsets.back());
    {
        std::vector<std::uint32_t> cursor(t.vertex_face_offsets.begin(), t.vertex_face_offsets.end() - 1);
        for (std::uint32_t f = 0; f < nf; ++f) for (auto v : tris[f]) t.vertex_face_list[cursor[v]++] = f;
    }
    std::fill(counts.begin(), counts.end(), 0);
    for (const auto& e : t.edges) { ++counts[e[0]]; ++counts[e[1]]; }
    t.vertex_edge_offsets = offsets_from_counts(counts);
    t.vertex_edge_list.resize(t.vertex_edge_offsets.back());
    {
        std::vector<std::uint32_t> cursor(t.vertex_edge_offsets.begin(), t.vertex_edge_offsets.end() - 1);
        for (std::uint32_t e = 0; e < ne; ++e) {
            t.vertex_edge_list[cursor[t.edges[e][0]]++] = e;
            t.vertex_edge_list[cursor[t.edges[e][1]]++] = e;
        }
    }

    // 5. Vertex flags.
    t.vertex_is_boundary.assign(nv, 0);
    t.vertex_is_nonmanifold.assign(nv, 0);
    t.vertex_is_isolated.assign(nv, 0);
    for (std::uint32_t e = 0; e < ne; ++e) {
        if (t.edge_is_boundary[e]) t.vertex_is_boundary[t.edges[e][0]] = t.vertex_is_boundary[t.edges[e][1]] = 1;
    }
    parallel_for_dynamic(threads, nv_signed, 1024, [&](long long vs) {
        // A local union-find over the vertex's faces, in storage kept per thread so that it is
        // not allocated again for every vertex.
        thread_local std::vector<std::uint32_t> parent;
        const auto v = static_cast<std::uint32_t>(vs);
        const auto faces = t.faces_of_vertex(v);
        if (faces.size() == 0) {
            t.vertex_is_isolated[v] = 1;
            return;
        }
        parent.resize(faces.size());
        std::iota(parent.begin(), parent.end(), 0u);
        auto local = [&](std::uint32_t f) {
            return static_cast<std::uint32_t>(std::lower_bound(faces.begin(), faces.end(), f) - faces.begin());
        };
        auto find = [&](std::uint32_t x) {
            while (parent[x] != x) x = parent[x] = parent[parent[x]];
            return x;
        };
        bool on_nonmanifold_edge = false;
        for (auto e : t.edges_of_vertex(v)) {
            const auto ef = t.faces_of_edge(e);
            if (ef.size() >= 3) {
                on_nonmanifold_edge = true;
                continue;
            }
            if (ef.size() == 2) {
                auto a = find(local(ef.first[0])), b = find(local(ef.first[1]));
                if (a != b) parent[std::max(a, b)] = std::min(a, b);
            }
        }
        std::size_t fans = 0;
        for (std::uint32_t i = 0; i < parent.size(); ++i) fans += find(i) == i;
        t.vertex_is_nonmanifold[v] = on_nonmanifold_edge || fans > 1;
    });

    // 6. Boundary loops: walk boundary edges, leaving each vertex along its face-orientation
    // successor where there is one.
    {
        std::vector<std::uint32_t> boundary_half(ne, 0);  // the half-edge of each boundary edge
        for (std::uint32_t e = 0; e < ne; ++e) {
            if (t.edge_is_boundary[e]) {
                const auto f = t.edge_face_list[t.edge_face_offsets[e]];
                for (std::uint32_t i = 0; i < 3; ++i) {
                    if (t.face_edges[f][i] == e) boundary_half[e] = 3 * f + i;
                }
            }
        }
        std::vector<std::uint8_t> used(ne, 0);
        for (std::uint32_t e0 = 0; e0 < ne; ++e0) {
            if (!t.edge_is_boundary[e0] || used[e0]) continue;
            std::vector<std::uint32_t> loop;
            const auto start = from(boundary_half[e0]);
            used[e0] = 1;
            loop.push_back(start);
            std::uint32_t current = to(boundary_half[e0]);
            while (current != start) {
                loop.push_back(current);
                std::optional<std::uint32_t> next, fallback;
                for (auto e : t.edges_of_vertex(current)) {
                    if (!t.edge_is_boundary[e] || used[e]) continue;
                    if (from(boundary_half[e]) == current) { next = e; break; }
                    if (!fallback) fallback = e;
                }
                if (!next) next = fallback;
                if (!next) break;  // an open chain (only with non-manifold or inconsistent input)
                used[*next] = 1;
                const auto& edge = t.edges[*next];
                current = edge[0] == current ? edge[1] : edge[0];
            }
            t.boundary_loops.push_back(std::move(loop));
        }
    }

    // 7. Connected components over shared vertices.
    {
        UnionFind uf(nv);
        for (const auto& tri : tris) {
            uf.unite(tri[0], tri[1]);
            uf.unite(tri[0], tri[2]);
        }
        std::vector<std::uint32_t> id(nv, UINT32_MAX);
        t.face_component.resize(nf);
        for (std::uint32_t f = 0; f < nf; ++f) {
            const auto r = uf.find(tris[f][0]);
            if (id[r] == UINT32_MAX) id[r] = static_cast<std::uint32_t>(t.component_count++);
            t.face_component[f] = id[r];
        }
    }

    // 8. Counts and Euler characteristic.
    for (std::size_t e = 0; e < ne; ++e) {
        t.boundary_edge_count += t.edge_is_boundary[e];
        t.nonmanifold_edge_count += t.edge_is_nonmanifold[e];
        t.inconsistent_edge_count += t.edge_is_inconsistent[e];
    }
    for (std::size_t v = 0; v < nv; ++v) {
        t.isolated_vertex_count += t.vertex_is_isolated[v];
        t.boundary_vertex_count += t.vertex_is_boundary[v];
        t.nonmanifold_vertex_count += t.vertex_is_nonmanifold[v];
    }
    t.referenced_vertex_count = nv - t.isolated_vertex_count;
    t.euler_characteristic = static_cast<long long>(t.referenced_vertex_count) - static_cast<long long>(ne) +
                             static_cast<long long>(nf);
    t.euler_characteristic_file = static_cast<long long>(nv) - static_cast<long long>(ne) + static_cast<long long>(nf);
    return t;
}

}  // namespace baryviz
