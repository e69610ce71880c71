// Light positions for a camera, and the uniforms of the lighting shaders (lighting.hpp,
// shaders/phong_model.hpp).
#include "baryviz/vis/lighting.hpp"
#include "baryviz/vis/shaders/phong_model.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace baryviz::vis {

std::vector<WorldLight> world_lights(const Lighting& lighting, const Camera& camera, const glm::dvec3& target) {
    const glm::dvec3 eye(camera.eye);
    const glm::dvec3 to_target = target - eye;
    double distance = std::sqrt(glm::dot(to_target, to_target));
    if (!(distance > 0.0)) distance = 1.0;
    // View space -> world space: the inverse of the view matrix (a rigid motion, or the identity
    // for the window camera, whose eye is then simply far along +z).
    const glm::dmat4 inverse_view = glm::inverse(glm::dmat4(camera.view));
    std::vector<WorldLight> out;
    const std::size_t n = std::min<std::size_t>(lighting.lights.size(), kMaxLights);
    for (std::size_t j = 0; j < n; ++j) {
        const PointLight& light = lighting.lights[j];
        glm::dvec3 world;
        if (camera.orthographic_window) {
            world = eye + glm::dvec3(light.position) * distance;
        } else {
            world = glm::dvec3(inverse_view * glm::dvec4(glm::dvec3(light.position) * distance, 1.0));
        }
        out.push_back({glm::vec3(world), light.intensity});
    }
    return out;
}

PhongUniforms make_phong_uniforms(const Lighting& lighting, const std::vector<WorldLight>& lights, const glm::vec3& eye) {
    PhongUniforms u;
    u.emission = lighting.material.emission;
    u.ambient = lighting.material.ambient;
    u.ambient_intensity = lighting.ambient_intensity;
    u.diffuse = lighting.material.diffuse;
    u.specular = lighting.material.specular;
    u.shininess = std::max(lighting.material.shininess, 0);
    u.light_count = static_cast<int>(std::min<std::size_t>(lights.size(), kMaxLights));
    float total = 0.0f;
    for (int j = 0; j < u.light_count; ++j) {
        u.lights[j] = lights[j];
        const glm::vec3& i = lights[j].intensity;
        total += (i.x + i.y + i.z) / 3.0f;
    }
    u.total_intensity = total;
    u.eye = eye;
    u.data_floor = lighting.data_floor;
    return u;
}

}  // namespace baryviz::vis
