// vis::OverlayColorFragmentShader (src/vis/overlay_passes.cpp): one colour, for the GL lines of
// --wireframe-style lines (vis::kWireframeLineColor) and the GL points of --points
// (vis::kPointColor); drawn after position.vert.glsl.
uniform vec4 overlay_color;
out vec4 color;

void main() { color = overlay_color; }
