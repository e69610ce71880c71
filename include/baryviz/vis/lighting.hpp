#pragma once
// Lights and material of a scene (the inputs of the Phong model, thesis §1.3).
//
// Lights are point lights that move with the camera: a light's `position` is given in VIEW space
// (camera at the origin looking down −Z, +Y up) in units of the viewing distance D, the distance
// from the eye to the centre of the mesh's bounding box. So (0, 0, 0) is a headlight and
// (−0.5, 0.7, 0) sits beside the eye, up and to the left, whatever the mesh's size. world_lights()
// turns them into world-space positions for one camera.
//
// The default rig is a key light up-left of the eye and a weaker fill light down-right, white,
// with a little ambient light; the default material is a light grey with a white highlight.
//
// Colour space: lighting multiplies the colours as they are stored, sRGB-encoded display values
// (colormap.hpp), exactly as the thesis's GLSL does; decoding to linear light first would need
// pow(), which this reference path avoids. A lit data colour is therefore a darker shade of the
// map colour in encoded space, never a hue that is not on the map's line towards black.
#include "baryviz/vis/camera.hpp"

#include <vector>

#include <glm/vec3.hpp>

namespace baryviz::vis {

struct PointLight {
    glm::vec3 position{0.0f};   // view space, in units of the viewing distance (see above)
    glm::vec3 intensity{1.0f};  // I_j, RGB
};

struct Material {
    glm::vec3 emission{0.0f};                  // I_e
    glm::vec3 ambient{0.75f, 0.75f, 0.78f};    // ρ_a
    glm::vec3 diffuse{0.75f, 0.75f, 0.78f};    // ρ_d
    glm::vec3 specular{0.25f, 0.25f, 0.25f};   // ρ_s
    int shininess = 32;                        // k, an integer so cos^k needs no pow()
};

// Shader-side limit, as a GLSL uniform array would have.
inline constexpr int kMaxLights = 4;

struct Lighting {
    glm::vec3 ambient_intensity{0.22f};  // I_A
    std::vector<PointLight> lights = {{{-0.5f, 0.7f, 0.0f}, glm::vec3(0.72f)},
                                      {{0.8f, -0.3f, 0.2f}, glm::vec3(0.28f)}};
    Material material;
    // Data modes: the data colour is multiplied by m = data_floor + (1 − data_floor)·d, d in
    // [0, 1] the diffuse term of the lights (normalised by their total intensity), so lighting
    // shows the shape but never darkens a data colour below data_floor of itself.
    float data_floor = 0.6f;
};

// World-space light positions for a camera. `target` is the point the camera looks at (the
// bounding box's centre for fit_camera); D = |eye − target|. At most kMaxLights are used (the
// rest are ignored).
struct WorldLight {
    glm::vec3 position;
    glm::vec3 intensity;
};
std::vector<WorldLight> world_lights(const Lighting& lighting, const Camera& camera, const glm::dvec3& target);

}  // namespace baryviz::vis
