#pragma once
// Per-sample coverage of a multisampled draw (GL 4.6 §14.3.1, "Multisampling"; §14.6.6,
// "Polygon Multisample Rasterization"): which samples of a pixel a triangle covers.
//
// A sample is covered by exactly the test that covers a pixel centre (setup.hpp: the three
// integer edge functions and the fill rule's bias, E_i + bias_i >= 0), evaluated at the
// sample's position instead of the centre. The position is the framebuffer's SamplePattern
// (sample_pattern.hpp) snapped to the sub-pixel grid (snap_sample_offset), so it is an integer
// point of the same grid as the vertices and every sample test is exact. Setup's grid has pixel
// (X, Y)'s centre at (X·2^bits, Y·2^bits); a sample at (p_x, p_y) from the pixel's corner lies
// at (X·2^bits + snap(p_x) − 2^(bits−1), ...): the centre plus an offset in
// [−2^(bits−1), 2^(bits−1)] on each axis. E being linear, E(sample) = E(centre) + A·dx + B·dy.
//
// Two triangles sharing an edge see it with opposite (A, B) and biases 0 / −1, so a sample
// lying exactly on it is covered by exactly one of them, as a pixel centre is: coverage is
// watertight per sample (tests/pipeline/test_msaa_coverage.cpp).
//
// Does NOT: decide where the fragment shader is evaluated (centre, centroid or sample: tile_raster.hpp),
// nor test or write samples (fragment_ops.hpp), nor resolve them (framebuffer.hpp).
//
// Limits: the offsets add |A|·2^(bits−1) + |B|·2^(bits−1) to an edge value's magnitude; the
// guard band (primitive.hpp, kSnappedLimit) keeps every product far inside 64 bits.
#include "baryviz/pipeline/sample_pattern.hpp"
#include "baryviz/pipeline/setup.hpp"

#include <array>
#include <cstdint>

namespace baryviz::detail {

// The samples of a pattern as offsets from the pixel centre, in sub-pixel units.
struct SampleOffsets {
    int count = 1;
    std::array<std::int64_t, kMaxSamples> dx{}, dy{};
};

inline SampleOffsets sample_offsets(const SamplePattern& pattern, int subpixel_bits) {
    SampleOffsets o;
    o.count = pattern.count;
    const std::int64_t half = std::int64_t{1} << (subpixel_bits - 1);
    for (int s = 0; s < pattern.count; ++s) {
        o.dx[s] = snap_sample_offset(pattern.position[s].x, subpixel_bits) - half;
        o.dy[s] = snap_sample_offset(pattern.position[s].y, subpixel_bits) - half;
    }
    return o;
}

// The unbiased edge values of sample s of pixel (x, y).
inline std::array<std::int64_t, 3> edge_values_at_sample(const TriangleEdges& t, int x, int y, const SampleOffsets& o,
                                                         int s) {
    const std::int64_t px = (std::int64_t{x} << t.subpixel_bits) + o.dx[s];
    const std::int64_t py = (std::int64_t{y} << t.subpixel_bits) + o.dy[s];
    return {t.edge[0].at(px, py), t.edge[1].at(px, py), t.edge[2].at(px, py)};
}

// The covered samples of pixel (x, y): bit s for sample s.
inline std::uint32_t sample_coverage(const TriangleEdges& t, int x, int y, const SampleOffsets& o) {
    const std::int64_t px = std::int64_t{x} << t.subpixel_bits, py = std::int64_t{y} << t.subpixel_bits;
    std::array<std::int64_t, 3> centre;
    for (int i = 0; i < 3; ++i) centre[i] = t.edge[i].at(px, py) + t.edge[i].bias;
    std::uint32_t mask = 0;
    for (int s = 0; s < o.count; ++s) {
        bool inside = true;
        for (int i = 0; i < 3; ++i) inside = inside && centre[i] + t.edge[i].a * o.dx[s] + t.edge[i].b * o.dy[s] >= 0;
        if (inside) mask |= 1u << s;
    }
    return mask;
}

// The pixels whose samples a triangle with pixel-centre bounds `b` may cover: one more pixel on
// every side (a sample lies at most half a pixel from its centre).
inline PixelRect sample_bounds(const PixelRect& b) { return {b.x0 - 1, b.y0 - 1, b.x1 + 1, b.y1 + 1}; }

}  // namespace baryviz::detail
