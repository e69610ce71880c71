// vis::FlatVertexShader = vis::PhongVertexShader = SurfaceVertexShader<NoPayload> (surface.hpp):
// world position and normal through, nothing else.
#include "surface.glsl"

out Vertex { SurfaceVaryings varyings; } vs_out;  // NoPayload::Output
#include "surface_vertex_shader.glsl"

void payload(SurfaceVertex vertex) {}
