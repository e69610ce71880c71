// The measured tolerances of the OpenGL backend against the reference (tolerance.hpp): they
// are part of each mode's descriptor, vis::RenderMode::gpu_tolerance (src/vis/render.cpp).
#include "baryviz/gl/tolerance.hpp"

#include "baryviz/vis/scene.hpp"

#include <string_view>

namespace baryviz::gl {

Tolerance default_tolerance(std::string_view mode) {
    for (const vis::RenderMode& m : vis::render_modes()) {
        if (m.name == mode) return m.gpu_tolerance;
    }
    return {.reason = "no measured tolerance for this mode: exact"};
}

}  // namespace baryviz::gl
