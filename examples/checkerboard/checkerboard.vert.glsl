#version 450 core
// The GLSL twin of checkerboard::VertexShader (checkerboard.hpp).
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

uniform mat4 mvp;

out Varyings {
    vec3 object_position;
    vec3 normal;
} v;

void main() {
    gl_Position = mvp * vec4(position, 1.0);
    v.object_position = position;
    v.normal = normal;
}
