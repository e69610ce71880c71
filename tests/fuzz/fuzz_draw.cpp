// libFuzzer harness: the public draw API (pipeline/draw.hpp) on arbitrary triangles and state.
//
// The bytes decode (decode_draw below) into a small framebuffer (1..40 pixels a side, RGBA8 or
// RGBA32F), a RenderState (viewport, sub-pixel bits, culling, scissor, all depth functions, depth
// writes, polygon offset, blending with every equation and factor, write masks, blend constant)
// and up to 12 vertices of arbitrary float bit patterns: a one-byte tag picks a value known to
// be troublesome (huge, NaN, infinities, w ≈ 0 and w < 0, denormals, the float range's ends) or
// the next four bytes as raw bits. The remaining bytes are indices (255: one out of range).
//
// The draw runs three times: 1 thread with one tile size, 2 threads with another, 2 threads
// with a third. Checked, besides "no crash, no sanitizer report (UBSan sees every float-to-int
// conversion), InputError with one line or success":
//   * all three draws refuse (InputError) or all succeed, and then give the same colour and
//     depth buffers bit for bit (draw.hpp: "The thread count and the tile size change nothing");
//   * every depth in the buffer is finite and in [0, 1];
//   * every fragment the shader sees that is not a helper has its pixel inside the framebuffer
//     (and inside the scissor rectangle when it is on) and a finite window depth in [0, 1].
#include "baryviz/pipeline/draw.hpp"
#include "fuzz_support.hpp"

#include <array>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

using namespace baryviz;
using fuzz::fuzz_fail;
using fuzz::fuzz_require;

namespace {

struct Vertex {
    glm::vec4 position;  // clip space, as given
    glm::vec4 color;
};
struct Smooth {
    glm::vec4 color;
};
struct NoPerspective {
    float t;
};
using VOut = ShaderVertex<Smooth, NoPerspective>;

struct PassVertexShader {
    using Input = Vertex;
    using Output = VOut;
    Output operator()(const Vertex& v) const {
        Output o;
        o.position = v.position;
        o.smooth.color = v.color;
        o.noperspective.t = v.color.r;
        return o;
    }
};

// Writes the interpolated colour (its alpha plus a derivative, so helper lanes matter), discards
// where the colour's green is below -1, and checks each covered fragment's coordinates.
struct CheckingFragmentShader {
    int width, height;
    Scissor scissor;
    FragmentResult operator()(const Fragment<VOut>& f, glm::vec4& color) const {
        if (!f.helper) {
            const float x = f.frag_coord.x, y = f.frag_coord.y, z = f.frag_coord.z;
            if (!(x > 0.0f && x < static_cast<float>(width) && y > 0.0f && y < static_cast<float>(height))) {
                fuzz_fail("a fragment outside the framebuffer: " + std::to_string(x) + ", " + std::to_string(y));
            }
            if (scissor.enabled) {
                const int px = static_cast<int>(x), py = static_cast<int>(y);
                fuzz_require(px >= scissor.x && px - scissor.x < scissor.width && py >= scissor.y &&
                                 py - scissor.y < scissor.height,
                             "a fragment outside the scissor rectangle");
            }
            if (!(z >= 0.0f && z <= 1.0f)) fuzz_fail("a fragment's window depth is not in [0, 1]: " + std::to_string(z));
        }
        if (f.smooth.color.g < -1.0f) return FragmentResult::discard;
        color = f.smooth.color;
        color.a += dFdx(f, [](const Fragment<VOut>& q) { return q.noperspective.t; });
        return FragmentResult::keep;
    }
};

// One byte picks a troublesome value, or (tags >= 160) the next four bytes are the float's bits.
float next_float(fuzz::ByteReader& in) {
    static const float kValues[] = {
        0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -0.5f, 2.0f, -2.0f,
        1e-7f, -1e-7f, 1e-30f, -1e-30f, 2.9e-39f, -2.9e-39f,  // w ≈ 0; 1/w overflows below ~2.9e-39
        FLT_MIN, -FLT_MIN, FLT_TRUE_MIN, -FLT_TRUE_MIN, 1e30f, -1e30f, FLT_MAX, -FLT_MAX,
        std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
        std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::quiet_NaN(),
        0.99999994f, 1.0000001f, 1e10f, -1e10f, 16777216.0f, 8388608.5f,
    };
    constexpr unsigned kCount = sizeof kValues / sizeof kValues[0];
    const unsigned tag = in.byte();
    if (tag < kCount) return kValues[tag];
    if (tag < 160) return (static_cast<float>(tag) - 96.0f) / 32.0f;  // -2 .. 2 in steps of 1/32
    return in.raw<float>();
}

struct DrawCase {
    int width = 1, height = 1;
    ColorFormat format = ColorFormat::rgba8;
    DepthFormat depth = DepthFormat::depth32f_stencil8;
    RenderState state;
    std::array<int, 3> tile_sizes{};
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
};

DrawCase decode_draw(fuzz::ByteReader& in) {
    static constexpr int kTileSizes[] = {2, 4, 6, 8, 14, 16, 32, 64};
    DrawCase c;
    c.width = 1 + in.byte() % 40;
    c.height = 1 + in.byte() % 40;
    const std::uint8_t flags = in.byte();
    c.format = (flags & 1) ? ColorFormat::rgba32f : ColorFormat::rgba8;
    if (flags & 128) {  // the other float and unorm formats and depth formats (framebuffer.hpp)
        static constexpr ColorFormat kOther[] = {ColorFormat::rgba16f, ColorFormat::rg32f, ColorFormat::r32f,
                                                 ColorFormat::rg8, ColorFormat::r8};
        const std::uint8_t f = in.byte();
        if (f & 8) c.format = kOther[(f & 7) % 5];
        c.depth = static_cast<DepthFormat>((f >> 4) % 3);
    }
    RenderState& s = c.state;
    s.viewport = {0, 0, c.width, c.height};
    if (flags & 2) {
        s.viewport = {static_cast<std::int8_t>(in.byte()), static_cast<std::int8_t>(in.byte()), 1 + in.byte() % 64,
                      1 + in.byte() % 64};
    }
    s.subpixel_bits = kMinSubpixelBits + in.byte() % (kMaxSubpixelBits - kMinSubpixelBits + 1);
    s.cull = static_cast<CullMode>(in.byte() % 3);
    s.depth_test = static_cast<DepthTest>(in.byte() % 9);
    s.depth_write = (flags & 4) != 0;
    if (flags & 8) {
        s.scissor = {true, static_cast<std::int8_t>(in.byte()), static_cast<std::int8_t>(in.byte()), in.byte() % 48,
                     in.byte() % 48};
    }
    if (flags & 16) {
        s.polygon_offset = {true, next_float(in), next_float(in)};
    }
    if (flags & 32) {
        BlendState& b = s.blend;
        b.enabled = true;
        b.equation_rgb = static_cast<BlendEquation>(in.byte() % 5);
        b.equation_alpha = static_cast<BlendEquation>(in.byte() % 5);
        b.src_rgb = static_cast<BlendFactor>(in.byte() % 15);
        b.dst_rgb = static_cast<BlendFactor>(in.byte() % 15);
        b.src_alpha = static_cast<BlendFactor>(in.byte() % 15);
        b.dst_alpha = static_cast<BlendFactor>(in.byte() % 15);
        for (int i = 0; i < 4; ++i) s.blend_constant[i] = next_float(in);
    }
    if (flags & 64) {
        const std::uint8_t m = in.byte();
        s.blend.write_mask = {(m & 1) != 0, (m & 2) != 0, (m & 4) != 0, (m & 8) != 0};
    }
    for (int& t : c.tile_sizes) t = kTileSizes[in.byte() % 8];
    const int vertex_count = 1 + in.byte() % 12;
    for (int v = 0; v < vertex_count; ++v) {
        Vertex vertex;
        for (int i = 0; i < 4; ++i) vertex.position[i] = next_float(in);
        for (int i = 0; i < 4; ++i) vertex.color[i] = next_float(in);
        c.vertices.push_back(vertex);
    }
    while (in.left() > 0 && c.indices.size() < 96) {
        const std::uint8_t b = in.byte();
        c.indices.push_back(b == 255 ? static_cast<std::uint32_t>(vertex_count) : b % vertex_count);
    }
    return c;
}

struct Result {
    bool refused = false;
    std::string message;
    ImageRGBA32F color, depth;
};

Result run(const DrawCase& c, int threads, int tile_size) {
    Result r;
    FramebufferLayout layout;
    layout.color = {c.format};
    layout.depth = c.depth;
    Framebuffer fb(c.width, c.height, layout);
    fb.clear(glm::vec4(0.25f, 0.5f, 0.75f, 1.0f), 1.0f, threads);
    RenderState state = c.state;
    state.threads = threads;
    state.tile_size = tile_size;
    try {
        draw(fb, state, PassVertexShader{}, CheckingFragmentShader{c.width, c.height, state.scissor},
             std::span<const Vertex>(c.vertices), std::span<const std::uint32_t>(c.indices));
    } catch (const InputError& e) {
        fuzz::check_one_line(e);
        r.refused = true;
        r.message = e.what();
        return r;
    }
    r.color = fb.read_rgba32f(threads);
    r.depth = fb.read_depth(threads);
    return r;
}

bool same_bits(const ImageRGBA32F& a, const ImageRGBA32F& b) {
    return a.width == b.width && a.height == b.height && a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::ByteReader in(data, size);
    const DrawCase c = decode_draw(in);
    const Result one = run(c, 1, c.tile_sizes[0]);
    const Result two = run(c, 2, c.tile_sizes[1]);
    const Result three = run(c, 2, c.tile_sizes[2]);
    fuzz_require(one.refused == two.refused && one.refused == three.refused && one.message == two.message &&
                     one.message == three.message,
                 "the thread count or tile size changed whether or how the draw is refused: '" + one.message +
                     "' / '" + two.message + "' / '" + three.message + "'");
    if (one.refused) return 0;
    fuzz_require(same_bits(one.color, two.color) && same_bits(one.color, three.color),
                 "colour differs between 1 and 2 threads or between tile sizes");
    fuzz_require(same_bits(one.depth, two.depth) && same_bits(one.depth, three.depth),
                 "depth differs between 1 and 2 threads or between tile sizes");
    for (std::size_t i = 0; i < one.depth.pixels.size(); i += 4) {
        const float d = one.depth.pixels[i];
        if (!(d >= 0.0f && d <= 1.0f)) fuzz_fail("a depth in the buffer is not in [0, 1]: " + std::to_string(d));
    }
    return 0;
}
