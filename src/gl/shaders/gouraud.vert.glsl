// vis::GouraudVertexShader = SurfaceVertexShader<GouraudPayload> (gouraud.hpp): the Phong colour
// per vertex (and no world position or normal).
#include "gouraud.glsl"

#define NO_WORLD_VARYINGS
out Vertex { GouraudVaryings varyings; } vs_out;  // GouraudPayload::Output
#include "surface_vertex_shader.glsl"

uniform PhongUniforms phong;

void payload(SurfaceVertex vertex) { vs_out.varyings.color = phong_intensity(phong, vertex.position, vertex.normal); }
