// The vertex buffer layout of every mode: vis::SurfaceVertex (include/baryviz/vis/shaders/surface.hpp).
layout(location = 0) in vec3 aPos;     // SurfaceVertex::position (model = identity)
layout(location = 1) in vec3 aNormal;  // SurfaceVertex::normal (angle-weighted vertex normal)
layout(location = 2) in float aValue;  // SurfaceVertex::value (vertex data; NaN = no data)
layout(location = 3) in vec3 aColor;   // SurfaceVertex::color (per-vertex colours)
