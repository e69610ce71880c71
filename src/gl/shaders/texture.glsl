// Mode `texture`: the varyings of include/baryviz/vis/shaders/texture.hpp.
#include "surface.glsl"

struct TextureVaryings {
    vec3 world_position;
    vec3 world_normal;
    vec2 uv;
};
