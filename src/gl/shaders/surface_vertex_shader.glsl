// vis::SurfaceVertexShader<Payload> (include/baryviz/vis/shaders/surface.hpp), the vertex stage of
// every surface mode: gl_Position, the world position and normal, then the mode's payload.
//
// A mode's .vert.glsl declares its output (Payload::Output) and then includes this file:
//     out Vertex { <smooth struct> varyings; [flat <flat struct> flat_varyings;] } vs_out;
// (`#define NO_WORLD_VARYINGS` before it when the smooth struct has no world_position and
// world_normal: gouraud's, the C++ WorldVaryings concept); after it, it declares the payload's
// members as uniforms and defines
//     void payload(SurfaceVertex vertex)  // writes the rest of vs_out (the C++ `o`)
#include "surface.glsl"
#include "surface_vertex.glsl"

// vis::SurfaceVertex: the attributes of surface_vertex.glsl as one value.
struct SurfaceVertex {
    vec3 position;
    vec3 normal;
    float value;
    vec3 color;
};

uniform mat4 view_projection;

void payload(SurfaceVertex vertex);

void main() {
    SurfaceVertex vertex = SurfaceVertex(aPos, aNormal, aValue, aColor);
    gl_Position = clip_position(view_projection, vertex.position);
#ifndef NO_WORLD_VARYINGS
    vs_out.varyings.world_position = vertex.position;
    vs_out.varyings.world_normal = vertex.normal;
#endif
    payload(vertex);
}
