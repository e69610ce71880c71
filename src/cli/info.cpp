// `baryviz info MESH|--shape S`: what the mesh is, topologically and geometrically.
#include "args.hpp"
#include "commands.hpp"
#include "mesh_input.hpp"

#include "baryviz/geometry/face_geometry.hpp"
#include "baryviz/mesh/topology.hpp"
#include "baryviz/mesh/weld.hpp"

#include <cstdio>
#include <iostream>

namespace baryviz::cli {

namespace {

std::string vec3(const glm::dvec3& v) {
    char buffer[96];
    std::snprintf(buffer, sizeof buffer, "(%.9g, %.9g, %.9g)", v.x, v.y, v.z);
    return buffer;
}

std::string num(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", x);
    return buffer;
}

}  // namespace

int run_info(int argc, char** argv) {
    ArgParser p("info", "MESH | --shape NAME[:params] [--weld]",
                "Prints the mesh's counts and topology (edges, boundary loops, non-manifold elements, connected\n"
                "components, Euler characteristic, genus), its bounding box and its degenerate faces.\n"
                "Topology is by position index, so texture and normal seams of OBJ files are not boundaries.");
    add_mesh_input_options(p);
    if (!p.parse(argc, argv)) return 0;
    const Mesh mesh = mesh_from_arguments(p);
    const MeshTopology t = build_topology(mesh);
    const FaceGeometry faces = compute_face_geometry(mesh);
    const BoundingBox box = bounding_box(mesh);
    const double volume = signed_volume(mesh);

    auto& out = std::cout;
    out << "mesh: " << mesh.source << "\n";
    out << "vertices: " << mesh.positions.size() << " (" << t.referenced_vertex_count << " referenced, "
        << t.isolated_vertex_count << " unreferenced)\n";
    out << "faces: " << mesh.triangles.size() << " triangles\n";
    out << "edges: " << t.edges.size() << "\n";
    out << "closed: " << (t.is_closed() ? "yes" : "no") << " (every edge in exactly 2 faces)\n";
    out << "boundary: " << t.boundary_edge_count << " edges, " << t.boundary_vertex_count << " vertices, "
        << t.boundary_loops.size() << " loops\n";
    out << "non-manifold: " << t.nonmanifold_edge_count << " edges, " << t.nonmanifold_vertex_count << " vertices\n";
    out << "inconsistently oriented edges: " << t.inconsistent_edge_count << "\n";
    out << "connected components: " << t.component_count << "\n";
    out << "euler characteristic: " << t.euler_characteristic << " (V - E + F over referenced vertices; "
        << t.euler_characteristic_file << " over all vertices)\n";
    if (const auto g = t.genus()) {
        out << "genus: " << *g << "\n";
    } else {
        out << "genus: undefined (the mesh is non-manifold or inconsistently oriented)\n";
    }
    out << "degenerate faces: " << faces.degenerate_count << " (zero area)\n";
    out << "duplicate positions: " << count_duplicate_positions(mesh) << " (--weld merges them)\n";
    out << "bounding box: min " << vec3(box.min) << " max " << vec3(box.max) << ", diagonal " << num(box.diagonal())
        << "\n";
    out << "surface area: " << num(faces.total_area) << "\n";
    out << "signed volume: " << num(volume);
    if (t.is_closed() && t.inconsistent_edge_count == 0) {
        out << (volume > 0 ? " (normals point outwards)" : volume < 0 ? " (faces wind clockwise seen from outside: normals point inwards)" : "");
    }
    out << "\n";
    out << "per-corner normals: " << (mesh.corner_normals.empty() ? "no" : "yes")
        << ", texture coordinates: " << (mesh.corner_uvs.empty() ? "no" : "yes") << "\n";
    return 0;
}

}  // namespace baryviz::cli
