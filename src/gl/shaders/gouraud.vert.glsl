// vis::GouraudVertexShader (gouraud.hpp): the Phong colour per vertex.
#include "gouraud.glsl"
#include "surface_vertex.glsl"

uniform mat4 view_projection;
uniform PhongUniforms phong;

out Vertex { GouraudVaryings varyings; } vs_out;

void main() {
    gl_Position = clip_position(view_projection, aPos);
    vs_out.varyings.colour = phong_intensity(phong, aPos, aNormal);
}
