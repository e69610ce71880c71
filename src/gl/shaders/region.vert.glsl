// vis::RegionVertexShader (regions.hpp): position and normal through, the vertex's colour
// and value as the per-vertex payload of the region geometry stage. Used by max-diagram,
// edge-regions, edge-linear and face-flat.
#include "regions.glsl"
#include "surface_vertex.glsl"

uniform mat4 view_projection;

out Vertex {
    SurfaceVaryings varyings;
    flat VertexPayload flat_varyings;
} vs_out;

void main() {
    gl_Position = clip_position(view_projection, aPos);
    vs_out.varyings.world_position = aPos;
    vs_out.varyings.world_normal = aNormal;
    vs_out.flat_varyings.colour = aColor;
    vs_out.flat_varyings.value = aValue;
}
