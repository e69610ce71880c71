// vis::TextureVertexShader = SurfaceVertexShader<TexturePayload> (texture.hpp): the world
// position and normal, and the corner's (u, v), which the mode's per-corner vertex buffer carries
// in SurfaceVertex::color.xy (vis/texture_mode.hpp).
#include "texture.glsl"

out Vertex { TextureVaryings varyings; } vs_out;  // TexturePayload::Output
#include "surface_vertex_shader.glsl"

void payload(SurfaceVertex vertex) { vs_out.varyings.uv = vertex.color.xy; }
