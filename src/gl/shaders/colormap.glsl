// vis::ColorMap's lookup (include/baryviz/vis/colormap.hpp): normalise(value, range), then at(t).
// The table and at(t) are generated from the scene's map by vis::glsl_colormap_function() into
// "colormap_table.glsl" as colour_map_at(t), with colour_map_normalisation saying how a value
// becomes t (kLinear or kZeroCentred).
#include "value_range.glsl"

const int kLinear = 0;       // vis::Normalisation::Linear
const int kZeroCentred = 1;  // vis::Normalisation::ZeroCentred

#include "colormap_table.glsl"

const vec3 no_data_color = vec3(0.5, 0.5, 0.5);

// ColorMap::normalise for a value that is not NaN.
float colour_map_normalise(float v, ValueRange range) {
    float lo = range.lo;
    float hi = range.hi;
    if (colour_map_normalisation == kLinear) {
        if (!(lo < hi)) return 0.5;
        if (v <= lo) return 0.0;
        if (v >= hi) return 1.0;
        return (v - lo) / (hi - lo);
    }
    if (v < lo) v = lo;
    if (v > hi) v = hi;
    if (v < 0.0) return 0.5 - 0.5 * (v / lo);
    if (v > 0.0) return 0.5 + 0.5 * (v / hi);
    return 0.5;
}

// ColorMap::map: NaN is the no-data colour.
vec3 colour_map(float value, ValueRange range) {
    if (isnan(value)) return no_data_color;
    return colour_map_at(colour_map_normalise(value, range));
}
