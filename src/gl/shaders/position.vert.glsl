// vis::PositionVertexShader (include/baryviz/vis/shaders/debug.hpp): positions in, clip space out.
// The vertex shader of the debug modes barycentric, primitive-id and depth.
#include "surface.glsl"
#include "surface_vertex.glsl"

uniform mat4 view_projection;

void main() { gl_Position = clip_position(view_projection, aPos); }
