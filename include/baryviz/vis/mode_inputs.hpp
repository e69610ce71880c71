#pragma once
// What a mode's draw call is fed, prepared once from a Scene and its camera: the vertex buffer
// (positions, vertex normals, vertex values, vertex colours as float), the index buffer, the
// per-face wedge buffer of non-vertex data, and the uniforms (camera, lights, colour map, range,
// overlays). Backend-independent: the OpenGL backend uploads the same arrays and uniforms.
#include "baryviz/vis/scene.hpp"
#include "baryviz/util/default_init_allocator.hpp"
#include "baryviz/vis/shaders/surface.hpp"

#include <cstdint>
#include <vector>

namespace baryviz::vis {

struct ModeInputs {
    // Filled completely, in parallel, right after allocation: not zeroed first.
    template <class T>
    using Buffer = std::vector<T, DefaultInitAllocator<T>>;

    glm::mat4 view_projection{1.0f};
    Buffer<SurfaceVertex> vertices;     // colour = 0.5 + 0.5·normal (interpolate without data)
    Buffer<std::uint32_t> indices;      // three per triangle, in mesh order
    bool has_data = false;
    ElementData displayed;                // displayed_data(scene): after --average-to-vertices
    // For edge, halfedge, corner and face data: per face the three wedge values in corner order
    // (wedge i: the edge opposite corner i, halfedge 3f+i, corner 3f+i, or the face's value).
    std::vector<glm::vec3> per_face;
    DataColoring coloring;
    PhongUniforms phong;
    OverlayUniforms overlay;
    DataUniforms data;  // map, range, lit, phong, overlay together
};

// `scene.geometry` must be set (render() does it).
ModeInputs prepare_mode_inputs(const Scene& scene, const Camera& camera);

}  // namespace baryviz::vis
