// Lane-parallel shading (fragment_lanes.hpp, float_lanes.hpp): each lane computes the scalar
// instantiation's bits. Known answers for the lane operations against the scalar ones on every
// class of float (zeros, denormals, infinities, NaN, random bit patterns); derivatives against the
// scalar quad's; and whole draws of a shader written once over the fragment type, lane path
// against scalar path (RenderState::lane_shading), byte for byte on a 32-bit float target.
#include "baryviz/pipeline/draw.hpp"
#include "baryviz/pipeline/fragment_lanes.hpp"
#include "baryviz/pipeline/lane_interpolation.hpp"
#include "baryviz/pipeline/tile_raster.hpp"

#include <doctest/doctest.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace baryviz;

namespace {

// Both NaN, or the same bits.
bool same_float(float a, float b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}

// Floats of every class, then random bit patterns.
std::vector<float> test_floats() {
    const float inf = std::numeric_limits<float>::infinity();
    std::vector<float> v = {0.0f,    -0.0f, 1.0f,   -1.0f, 0.5f,   2.0f,   3.0f,   1e-40f, -1e-40f, 1e38f,
                            -1e38f,  inf,   -inf,   std::numeric_limits<float>::quiet_NaN(), 1e-45f, 0.1f,
                            -0.3f,   7.25f, 65504.0f, std::numeric_limits<float>::min()};
    std::mt19937 rng(7);
    for (int i = 0; i < 400; ++i) v.push_back(std::bit_cast<float>(static_cast<std::uint32_t>(rng())));
    return v;
}

}  // namespace

TEST_CASE("float lanes: each lane's +, -, *, /, sqrt, abs, min, max and select are the scalar operation's bits") {
    const std::vector<float> v = test_floats();
    const std::size_t n = v.size();
    long long compared = 0;
    for (std::size_t i = 0; i + 3 < n; i += 3) {
        for (std::size_t j = 0; j + 3 < n; j += 7) {
            const FloatLanes a = FloatLanes::of(v[i], v[i + 1], v[i + 2], v[i + 3]);
            const FloatLanes b = FloatLanes::of(v[j], v[j + 1], v[j + 2], v[j + 3]);
            const FloatLanes sum = a + b, difference = a - b, product = a * b, quotient = a / b;
            const FloatLanes root = lane_sqrt(a), magnitude = lane_abs(a), low = lane_min(a, b), high = lane_max(a, b);
            const FloatLanes chosen = select(a < b, a, b), negated = -a;
            const unsigned less = (a < b).bits(), greater_equal = (a >= b).bits();
            for (int l = 0; l < 4; ++l) {
                const float x = v[i + static_cast<std::size_t>(l)], y = v[j + static_cast<std::size_t>(l)];
                CAPTURE(x);
                CAPTURE(y);
                CHECK(same_float(sum[l], x + y));
                CHECK(same_float(difference[l], x - y));
                CHECK(same_float(product[l], x * y));
                CHECK(same_float(quotient[l], x / y));
                CHECK(same_float(root[l], std::sqrt(x)));
                CHECK(same_float(magnitude[l], std::fabs(x)));
                CHECK(same_float(low[l], std::min(x, y)));
                CHECK(same_float(high[l], std::max(x, y)));
                CHECK(same_float(chosen[l], x < y ? x : y));
                CHECK(same_float(negated[l], -x));
                CHECK(((less >> l) & 1u) == (x < y ? 1u : 0u));
                CHECK(((greater_equal >> l) & 1u) == (x >= y ? 1u : 0u));
                ++compared;
            }
        }
    }
    CHECK(compared > 10000);
    // select keeps a lane's bits exactly: -0.0 and a NaN's sign survive.
    const FloatLanes z = select(LaneMask{{-1, 0, -1, 0}}, FloatLanes::of(-0.0f, 1.0f, -std::numeric_limits<float>::quiet_NaN(), 2.0f),
                                FloatLanes(3.0f));
    CHECK(std::signbit(z[0]));
    CHECK(z[1] == 3.0f);
    CHECK((std::isnan(z[2]) && std::signbit(z[2])));
    CHECK(z[3] == 3.0f);
}

namespace {

struct Probe {
    glm::vec3 color;
    float value;
};
struct Linear {
    float t;
};
struct Tint {
    float amount;
};
using ProbeVertex = ShaderVertex<Probe, Linear, Tint>;

}  // namespace

TEST_CASE("lane derivatives equal the scalar quad's dFdx, dFdy and fwidth in every lane") {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> value(-4.0f, 4.0f);
    for (int trial = 0; trial < 200; ++trial) {
        std::array<Fragment<ProbeVertex>, 4> quad{};
        std::array<float, 4> s{};
        std::array<glm::vec3, 4> c{};
        for (int l = 0; l < 4; ++l) {
            // Some exact ties (equal neighbours: zero and signed-zero differences).
            s[static_cast<std::size_t>(l)] = trial % 5 == 0 ? 1.0f : value(rng);
            c[static_cast<std::size_t>(l)] = glm::vec3(value(rng), trial % 3 == 0 ? -0.0f : value(rng), value(rng));
            quad[static_cast<std::size_t>(l)].smooth.value = s[static_cast<std::size_t>(l)];
            quad[static_cast<std::size_t>(l)].smooth.color = c[static_cast<std::size_t>(l)];
            quad[static_cast<std::size_t>(l)].lane = l;
            quad[static_cast<std::size_t>(l)].quad = quad.data();
        }
        const FloatLanes lanes = FloatLanes::of(s[0], s[1], s[2], s[3]);
        const LaneVec3 vec(FloatLanes::of(c[0].x, c[1].x, c[2].x, c[3].x), FloatLanes::of(c[0].y, c[1].y, c[2].y, c[3].y),
                           FloatLanes::of(c[0].z, c[1].z, c[2].z, c[3].z));
        const FloatLanes dx = dFdx(lanes), dy = dFdy(lanes), width = fwidth(lanes);
        const LaneVec3 vec_width = fwidth(vec);
        const auto scalar_value = [](const Fragment<ProbeVertex>& q) { return q.smooth.value; };
        const auto vector_value = [](const Fragment<ProbeVertex>& q) { return q.smooth.color; };
        for (int l = 0; l < 4; ++l) {
            const Fragment<ProbeVertex>& f = quad[static_cast<std::size_t>(l)];
            CAPTURE(l);
            CHECK(same_float(dx[l], baryviz::dFdx(f, scalar_value)));
            CHECK(same_float(dy[l], baryviz::dFdy(f, scalar_value)));
            CHECK(same_float(width[l], baryviz::fwidth(f, scalar_value)));
            const glm::vec3 w = baryviz::fwidth(f, vector_value);
            CHECK(same_float(vec_width.x[l], w.x));
            CHECK(same_float(vec_width.y[l], w.y));
            CHECK(same_float(vec_width.z[l], w.z));
        }
    }
}

namespace {

struct ProbeInput {
    glm::vec4 clip;
    glm::vec3 color;
    float value;
    float t;
};

struct ProbeVertexShader {
    using Input = ProbeInput;
    using Output = ProbeVertex;
    Output operator()(const ProbeInput& in) const {
        Output o;
        o.position = in.clip;
        o.smooth.color = in.color;
        o.smooth.value = in.value;
        o.noperspective.t = in.t;
        o.flat.amount = in.value * 0.25f;
        return o;
    }
};

// The colour and verdict of the probe shader, written once over the fragment type: every kind of
// input (smooth vector and float, noperspective, flat, both barycentrics, gl_FragCoord,
// gl_FrontFacing), derivatives of a varying and of the barycentrics, a data-dependent select with
// a square root and a division, and a discard.
template <class F>
struct ProbeColor {
    using T = fragment_value_t<F>;
    T r, g, b, a;
    mask_t<T> keep;
};

template <class F>
ProbeColor<F> probe_color(const F& f) {
    using T = fragment_value_t<F>;
    const vec3_t<T> c = vec3_t<T>(smooth_varying(f, &Probe::color));
    const T v = smooth_varying(f, &Probe::value);
    const T t = noperspective_varying(f, &Linear::t);
    const auto bary_width = fwidth(f, [](const auto& q) { return q.barycentric_noperspective; });
    const T value_width = fwidth(f, [](const auto& q) { return smooth_varying(q, &Probe::value); });
    ProbeColor<F> out;
    out.r = c.x * bary_width.x + t * f.barycentric.y;
    out.g = select(v > 0.5f, c.y / v, lane_sqrt(c.z)) + value_width;
    out.b = f.frag_coord.z + f.frag_coord.w * 0.125f + f.frag_coord.x * 0.001f - f.frag_coord.y * 0.002f;
    out.a = (f.front_facing ? 1.0f : -1.0f) * f.flat.amount + f.barycentric_noperspective.z;
    out.keep = !(v < -0.5f);
    return out;
}

struct ProbeFragmentShader {
    static constexpr bool lane_parallel = true;
    std::atomic<long long>* lane_calls;
    FragmentResult operator()(const Fragment<ProbeVertex>& f, glm::vec4& color) const {
        const ProbeColor<Fragment<ProbeVertex>> p = probe_color(f);
        color = glm::vec4(p.r, p.g, p.b, p.a);
        return p.keep ? FragmentResult::keep : FragmentResult::discard;
    }
    unsigned operator()(const FragmentLanes<ProbeVertex>& f, LaneVec4& color) const {
        lane_calls->fetch_add(1, std::memory_order_relaxed);
        const ProbeColor<FragmentLanes<ProbeVertex>> p = probe_color(f);
        color = {p.r, p.g, p.b, p.a};
        return p.keep.bits();
    }
};

// Random triangles in clip space with w from 0.3 to 3 (perspective, some clipped), small and
// large, overlapping, both windings.
std::vector<ProbeInput> probe_scene(unsigned seed, int triangles) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> centre(-1.0f, 1.0f), spread(0.01f, 0.6f), jitter(-1.0f, 1.0f), w(0.3f, 3.0f),
        unit(0.0f, 1.0f), value(-1.0f, 2.0f);
    std::vector<ProbeInput> v;
    for (int i = 0; i < triangles; ++i) {
        const float cx = centre(rng), cy = centre(rng), s = spread(rng);
        for (int k = 0; k < 3; ++k) {
            const float wk = w(rng);
            ProbeInput p;
            p.clip = glm::vec4((cx + s * jitter(rng)) * wk, (cy + s * jitter(rng)) * wk, (unit(rng) * 2.0f - 1.0f) * wk, wk);
            p.color = glm::vec3(unit(rng), unit(rng), unit(rng));
            p.value = value(rng);
            p.t = value(rng);
            v.push_back(p);
        }
    }
    return v;
}

struct ProbeImage {
    std::vector<float> color, depth;
    long long lane_calls = 0;
};

ProbeImage draw_probe(const std::vector<ProbeInput>& vertices, RenderState state, int size, int samples = 0) {
    Framebuffer fb = samples == 0 ? Framebuffer(size, size, ColorFormat::rgba32f) : Framebuffer(size, size, ColorFormat::rgba32f, samples);
    state.viewport = {0, 0, size, size};
    std::atomic<long long> calls{0};
    std::vector<std::uint32_t> indices(vertices.size());
    for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = static_cast<std::uint32_t>(i);
    draw(fb, state, ProbeVertexShader{}, ProbeFragmentShader{&calls}, std::span<const ProbeInput>(vertices),
         std::span<const std::uint32_t>(indices));
    ProbeImage out;
    const ImageRGBA32F c = fb.read_rgba32f(1), d = fb.read_depth(1);
    out.color.assign(c.pixels.begin(), c.pixels.end());
    out.depth.assign(d.pixels.begin(), d.pixels.end());
    out.lane_calls = calls.load();
    return out;
}

bool same_bits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

TEST_CASE("a shader written once over the fragment type gives the same bits on the lane and the scalar path") {
    const std::vector<ProbeInput> scene = probe_scene(2026, 600);
    for (const DepthTest depth : {DepthTest::less, DepthTest::off}) {
        for (const CullMode cull : {CullMode::none, CullMode::back}) {
            CAPTURE(static_cast<int>(depth));
            CAPTURE(static_cast<int>(cull));
            RenderState state;
            state.depth_test = depth;
            state.cull = cull;
            state.threads = 1;
            const ProbeImage lanes = draw_probe(scene, state, 192);
            state.lane_shading = false;
            const ProbeImage scalar = draw_probe(scene, state, 192);
            // The lane operator ran (and the scalar run never called it).
            CHECK(lanes.lane_calls > 1000);
            CHECK(scalar.lane_calls == 0);
            CHECK(same_bits(lanes.color, scalar.color));
            CHECK(same_bits(lanes.depth, scalar.depth));
            // The scene is not trivial: many pixels drawn, some discarded over drawn ones.
            long long drawn = 0;
            for (std::size_t i = 3; i < lanes.color.size(); i += 4) drawn += lanes.color[i] != 0.0f ? 1 : 0;
            CHECK(drawn > 192 * 192 / 2);
        }
    }
}

TEST_CASE("the lane path is byte-identical for 1, 2 and 7 threads and tile sizes 8, 16 and 128") {
    const std::vector<ProbeInput> scene = probe_scene(99, 400);
    RenderState state;
    state.threads = 1;
    state.tile_size = 64;
    const ProbeImage reference = draw_probe(scene, state, 160);
    for (const int threads : {1, 2, 7}) {
        for (const int tile : {8, 16, 128}) {
            CAPTURE(threads);
            CAPTURE(tile);
            state.threads = threads;
            state.tile_size = tile;
            const ProbeImage again = draw_probe(scene, state, 160);
            CHECK(same_bits(again.color, reference.color));
            CHECK(same_bits(again.depth, reference.depth));
        }
    }
}

TEST_CASE("where the lane path does not apply the scalar operator runs: stencil, multisampling") {
    const std::vector<ProbeInput> scene = probe_scene(5, 100);
    RenderState state;
    state.threads = 1;
    state.stencil.enabled = true;  // the general path: stencil test on
    const ProbeImage stencil = draw_probe(scene, state, 96);
    CHECK(stencil.lane_calls == 0);
    state.stencil.enabled = false;
    const ProbeImage plain = draw_probe(scene, state, 96);
    CHECK(plain.lane_calls > 0);
    // The stencil test passes everything (GL_ALWAYS by default): the same image either way.
    CHECK(same_bits(stencil.color, plain.color));
    CHECK(draw_probe(scene, state, 96, 4).lane_calls == 0);
}

TEST_CASE("quad interpolation equals the scalar barycentrics and attributes in every lane, the d <= 0 fallback too") {
    using V = ShaderVertex<Probe, Linear, Tint>;  // 4 smooth floats, 1 noperspective
    std::mt19937 rng(3);
    std::uniform_int_distribution<std::int64_t> coord(0, 64 << 8);
    std::uniform_real_distribution<float> attribute(-10.0f, 10.0f), w(0.5f, 4.0f);
    long long lanes = 0, fallbacks = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const std::array<SnappedVertex, 3> v = {SnappedVertex{coord(rng), coord(rng)}, SnappedVertex{coord(rng), coord(rng)},
                                                SnappedVertex{coord(rng), coord(rng)}};
        const std::optional<TriangleEdges> edges = setup_triangle(v, 8);
        if (!edges) continue;
        detail::SetupTriangle<V> t{};
        t.edges = *edges;
        t.inv_twice_area = 1.0 / static_cast<double>(edges->twice_area);
        // One vertex close to w = 0 in a third of the triangles: helper lanes beyond the opposite
        // edge then have sum lambda_i / w_i <= 0 (the fallback to lambda).
        const bool near_zero = trial % 3 == 0;
        for (int i = 0; i < 3; ++i) t.inv_w[static_cast<std::size_t>(i)] = 1.0 / (near_zero && i == 0 ? 1e-3 : w(rng));
        t.z = attribute_plane(attribute(rng) * 0.1f, attribute(rng) * 0.1f, attribute(rng) * 0.1f);
        for (auto& plane : t.attributes) plane = attribute_plane(attribute(rng), attribute(rng), attribute(rng));
        // Quads over the bounds and a margin of helper lanes around them.
        for (int y = detail::quad_origin(edges->bounds.y0 - 4); y < edges->bounds.y1 + 4; y += 2) {
            for (int x = detail::quad_origin(edges->bounds.x0 - 4); x < edges->bounds.x1 + 4; x += 2) {
                const detail::QuadScreen screen = detail::quad_screen(t, x, y);
                FragmentLanes<V> f;
                detail::interpolate_quad(t, x, y, 0x5u, screen, f);
                for (int l = 0; l < 4; ++l) {
                    const int px = x + (l & 1), py = y + (l >> 1);
                    const SampleBarycentrics b = barycentrics_from_edges(edge_values_at_pixel(t.edges, px, py), t.inv_twice_area, t.inv_w);
                    if (!(b.inv_w > 0.0)) ++fallbacks;
                    const float z = detail::sample_depth(t, b.screen[1], b.screen[2]);
                    bool same = same_float(screen.z[l], z) && same_float(f.frag_coord.w[l], static_cast<float>(b.inv_w)) &&
                                same_float(f.frag_coord.x[l], static_cast<float>(px) + 0.5f) &&
                                same_float(f.frag_coord.y[l], static_cast<float>(py) + 0.5f) &&
                                same_float(f.barycentric.y[l], static_cast<float>(b.perspective[1])) &&
                                same_float(f.barycentric_noperspective.z[l], static_cast<float>(b.screen[2]));
                    for (std::size_t k = 0; k < 4; ++k) {
                        same = same && same_float(f.smooth[k][l], evaluate(t.attributes[k], b.perspective[1], b.perspective[2]));
                    }
                    same = same && same_float(f.noperspective[0][l], evaluate(t.attributes[4], b.screen[1], b.screen[2]));
                    CHECK(same);
                    ++lanes;
                }
                CHECK(f.helper == 0xAu);  // the lanes not in `written` (0x5)
            }
        }
    }
    CHECK(lanes > 100000);
    CHECK(fallbacks > 100);
}
