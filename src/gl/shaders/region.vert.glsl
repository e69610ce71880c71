// vis::RegionVertexShader = SurfaceVertexShader<RegionPayload> (regions.hpp): the vertex's colour
// and value as the per-vertex payload of the region geometry stage. Used by max-diagram,
// edge-regions, edge-linear and face-flat.
#include "regions.glsl"

out Vertex { REGION_INPUT_VERTEX } vs_out;  // RegionPayload::Output
#include "surface_vertex_shader.glsl"

void payload(SurfaceVertex vertex) {
    vs_out.flat_varyings.color = vertex.color;
    vs_out.flat_varyings.value = vertex.value;
}
