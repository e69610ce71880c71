// vis::PhongVertexShader (phong.hpp): world position and normal through.
#include "surface.glsl"
#include "surface_vertex.glsl"

uniform mat4 view_projection;

out Vertex { SurfaceVaryings varyings; } vs_out;

void main() {
    gl_Position = clip_position(view_projection, aPos);
    vs_out.varyings.world_position = aPos;
    vs_out.varyings.world_normal = aNormal;
}
