#pragma once
// Mode `texture` -- a textured mesh: the Phong model of the thesis's §1.3 (phong_model.hpp) with
// the material's diffuse reflectance ρ_d multiplied by the colour a 2D texture gives at the
// fragment's texture coordinate (as an MTL file's map_Kd multiplies its Kd), or, unlit
// (`--unlit`), the texture's colour itself.
//
//   vertex:   SurfaceVertexShader<TexturePayload>: the world position and normal, and the corner's
//             (u, v), which the mode's vertex buffer carries in SurfaceVertex::color.xy (one vertex
//             per triangle corner, texture_mode.hpp), as smooth (perspective-correct) varyings;
//   fragment: c = texture(sampler2D, uv) -- GLSL 4.60 §8.9's texture() with the implicit LOD from
//             the quad's fine derivatives of uv (texture/sampler.hpp: λ per GL 4.6 §8.14.1, the
//             filter and wrap of SamplerState, §8.14.2 -- 8.14.3), then
//             lit:   I = phong_intensity with ρ_d' = ρ_d · c.rgb (per channel), the rest of the
//                    material and the lights unchanged (§1.3's sum, in phong_model.hpp's order);
//             unlit: I = c.rgb;
//             then the wireframe overlay (overlays.hpp); alpha 1 (the texture's alpha is not used).
//
// GLSL twin: src/gl/shaders/texture.vert.glsl, texture.frag.glsl, the varyings in texture.glsl.
//
// What it does NOT do: alpha (blending, alpha test), other MTL maps (map_Ka, map_Ks, bump),
// several textures per mesh, anisotropic filtering, sRGB decode of the texture (the PNG's codes
// are used as they are, like the colour maps' entries, colormap.hpp: display values, not light).
//
// Limits: the derivatives are those of the interpolated uv across the 2×2 quad (helper lanes
// included); on a GPU they may be coarse and log2 approximate, so the LOD, and at a mip
// transition the colour, differs within the tolerance the mode table gives.
#include "baryviz/texture/sampler.hpp"
#include "baryviz/texture/texture.hpp"
#include "baryviz/vis/shaders/surface.hpp"

namespace baryviz::vis {

// out vec3 world_position; out vec3 world_normal; out vec2 uv;
struct TextureVaryings {
    glm::vec3 world_position;
    glm::vec3 world_normal;
    glm::vec2 uv;
};
using TextureVertex = ShaderVertex<TextureVaryings>;

// uv from SurfaceVertex::color.xy (texture_mode.hpp fills it per corner).
struct TexturePayload {
    using Output = TextureVertex;
    void operator()(const SurfaceVertex& vertex, Output& o) const { o.smooth.uv = glm::vec2(vertex.color.x, vertex.color.y); }
};
using TextureVertexShader = SurfaceVertexShader<TexturePayload>;

struct TextureFragmentShader {
    const Texture* texture = nullptr;  // GLSL: uniform sampler2D scene_texture (unit 1)
    SamplerState sampler;              // GLSL: the texture object's and sampler object's state
    PhongUniforms phong;
    OverlayUniforms overlay;
    bool lit = true;

    FragmentResult operator()(const Fragment<TextureVertex>& f, glm::vec4& out) const {
        const glm::vec4 c = baryviz::texture(sampler, *texture, f, [](const Fragment<TextureVertex>& g) { return g.smooth.uv; });
        glm::vec3 rgb(c.x, c.y, c.z);
        if (lit) {
            PhongUniforms material = phong;
            material.diffuse = phong.diffuse * rgb;
            rgb = phong_intensity(material, f.smooth.world_position, f.smooth.world_normal);
        }
        out = glm::vec4(apply_wireframe(f, overlay, rgb), 1.0f);
        return FragmentResult::keep;
    }
};

}  // namespace baryviz::vis
