// vis::DepthFragmentShader (debug.hpp): window depth (gl_FragCoord.z) as grey.
out vec4 color;

void main() { color = vec4(vec3(gl_FragCoord.z), 1.0); }
