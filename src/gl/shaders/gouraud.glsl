// Mode `gouraud` (thesis 1.6): the varyings of include/baryviz/vis/shaders/gouraud.hpp.
#include "surface.glsl"

struct GouraudVaryings {
    vec3 color;
};
