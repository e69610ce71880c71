// Mode `flat` (thesis 1.5): the flat output of include/baryviz/vis/shaders/flat.hpp.
#include "surface.glsl"

struct FlatColor {
    vec3 color;
};
