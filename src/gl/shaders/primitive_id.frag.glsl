// vis::PrimitiveIdFragmentShader (debug.hpp): RGB = (gl_PrimitiveID + 1) as a 24-bit number, R
// the lowest byte. byte / 255 converts back to the same byte under the unorm8 rule.
out vec4 color;

vec4 encode_primitive_id(uint id) {
    uint v = id + 1u;
    return vec4(float(v & 0xFFu) / 255.0, float((v >> 8) & 0xFFu) / 255.0, float((v >> 16) & 0xFFu) / 255.0, 1.0);
}

void main() { color = encode_primitive_id(uint(gl_PrimitiveID)); }
