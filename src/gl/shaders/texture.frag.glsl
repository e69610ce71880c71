// vis::TextureFragmentShader (texture.hpp): texture() at the interpolated uv -- the implicit LOD
// from the quad's derivatives, the filter and wrap of the sampler object and texture object the
// backend binds on unit 1 (gl/texture.hpp, from Scene::texture_sampler) -- as the diffuse
// reflectance's factor of the Phong model, or as the colour when unlit; then the wireframe.
#include "texture.glsl"

uniform sampler2D scene_texture;  // texture unit 1
uniform PhongUniforms phong;
uniform OverlayUniforms overlay;
uniform bool lit;

in Fragment {
    TextureVaryings varyings;
    vec3 barycentric;
    noperspective vec3 barycentric_noperspective;
} f;

out vec4 color;

void main() {
    vec4 c = texture(scene_texture, f.varyings.uv);
    vec3 rgb = c.rgb;
    if (lit) {
        PhongUniforms material = phong;
        material.diffuse = phong.diffuse * rgb;
        rgb = phong_intensity(material, f.varyings.world_position, f.varyings.world_normal);
    }
    color = vec4(apply_wireframe(overlay, f.barycentric_noperspective, rgb), 1.0);
}
