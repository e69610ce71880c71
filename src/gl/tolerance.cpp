// The measured tolerances of the OpenGL backend against the reference (tolerance.hpp). Every
// number is explained in README.md, "Measured differences and tolerances"; measured with Mesa 22.3.6 llvmpipe
// (LLVM 15, 256 bits) over every built-in shape at 128², 256² and 512² (and 192×128-type
// wide images), with the default scene and the variants wireframe, borders, hard borders,
// isolines, depth test off, unlit, thesis and turbo maps, the colour route, vertex, corner and
// halfedge data. Each allowance is about twice the worst case seen.
#include "baryviz/gl/tolerance.hpp"

#include <string_view>

namespace baryviz::gl {

namespace {

struct Entry {
    std::string_view mode;
    Tolerance tolerance;
};

// T = 2 for the colour modes: the GPU interpolates in float from plane equations and the
// reference in double from exact edge values, so a channel may round to the other side of
// .5 -- once (1) or, after a non-linear step (normalisation, lighting, the map's lookup), twice.
// P = 0 everywhere: coverage is identical, so no edge may move.
const Entry kEntries[] = {
    {"barycentric", {2, 0, 10.0, "float plane-equation interpolation; slivers at silhouettes (up to ~0.06)"}},
    {"primitive-id", {0, 0, 4.0, "identical coverage; only depth ties at silhouettes show another triangle"}},
    {"depth", {1, 0, 1.0, "gl_FragCoord.z interpolated in float: one unit of 8-bit grey"}},
    {"interpolate", {2, 0, 6.0, "value interpolation; the no-data threshold known >= 1/2; silhouettes"}},
    {"flat", {2, 0, 4.0, "one colour per triangle: only depth ties at silhouettes"}},
    {"gouraud", {2, 0, 2.0, "colour interpolation; slivers at silhouettes"}},
    {"phong", {2, 0, 6.0, "two-sided lighting flips the normal where n.v = 0, at silhouettes"}},
    {"max-diagram", {2, 0, 24.0, "listing 1's ties and triple points; borders through pixel centres"}},
    {"vertex-flat", {2, 0, 24.0, "max-diagram ties and triple points; lighting at silhouettes"}},
    {"curvature-constant", {2, 0, 12.0, "max-diagram ties and triple points; the colour map's steps"}},
    {"curvature-gouraud", {2, 0, 6.0, "as interpolate"}},
    {"edge-regions", {2, 0, 30.0, "ties of the two smallest coordinates; borders through pixel centres"}},
    {"edge-linear", {2, 0, 16.0, "the Crouzeix-Raviart value amplifies coordinate errors by the data's range"}},
    {"face-flat", {2, 0, 6.0, "one value per face: depth ties and lighting at silhouettes"}},
};

}  // namespace

Tolerance default_tolerance(std::string_view mode) {
    for (const Entry& e : kEntries) {
        if (e.mode == mode) return e.tolerance;
    }
    return {0, 0, 0.0, "no measured tolerance for this mode: exact"};
}

}  // namespace baryviz::gl
