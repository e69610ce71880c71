#pragma once
// What the surface modes share: the vertex buffer layout, the world-space varyings, and the
// uniforms of the data modes (colour map, range, lighting, overlays).
//
// GLSL counterpart of the vertex layout:
//   layout (location = 0) in vec3 aPos;      // SurfaceVertex::position (model = identity)
//   layout (location = 1) in vec3 aNormal;   // SurfaceVertex::normal (angle-weighted vertex normal)
//   layout (location = 2) in float aValue;   // SurfaceVertex::value (vertex data; NaN = no data)
//   layout (location = 3) in vec3 aColor;    // SurfaceVertex::colour (per-vertex colours)
#include "baryviz/pipeline/shader.hpp"
#include "baryviz/vis/colormap.hpp"
#include "baryviz/vis/shaders/overlays.hpp"
#include "baryviz/vis/shaders/phong_model.hpp"
#include "baryviz/vis/value_range.hpp"

#include <array>
#include <cmath>
#include <span>

#include <glm/glm.hpp>

#include <type_traits>

namespace baryviz::vis {

// Trivial (no default member values), so that a buffer of them can be allocated without being
// written twice (ModeInputs::vertices); value-initialize it (SurfaceVertex{}) for zeros.
struct SurfaceVertex {
    glm::vec3 position;
    glm::vec3 normal;
    float value;
    glm::vec3 colour;
};
static_assert(std::is_trivially_default_constructible_v<SurfaceVertex>);

// out vec3 world_position; out vec3 world_normal;
struct SurfaceVaryings {
    glm::vec3 world_position;
    glm::vec3 world_normal;
};

inline glm::vec4 clip_position(const glm::mat4& view_projection, const glm::vec3& p) {
    return view_projection * glm::vec4(p, 1.0f);
}

inline bool is_nan(float x) { return x != x; }

// Uniforms of every data mode's fragment shader.
struct DataUniforms {
    const ColorMap* map = nullptr;  // GLSL: the table as a 1D texture or const array
    ValueRange range;
    bool lit = true;
    PhongUniforms phong;
    OverlayUniforms overlay;

    // The colour map applied to a value (NaN: the no-data colour).
    glm::vec3 colour_of(float value) const { return map->map(value, range); }
    // Lighting modulation (lighting.hpp, data_floor) when lit.
    glm::vec3 shade(const glm::vec3& colour, const glm::vec3& p, const glm::vec3& n) const {
        return lit ? colour * data_modulation(phong, p, n) : colour;
    }
};

}  // namespace baryviz::vis
