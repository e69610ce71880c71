// The displayed data and how they are coloured (scene.hpp: displayed_data, data_coloring).
#include "baryviz/vis/average_to_vertices.hpp"
#include "baryviz/vis/scene.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

namespace baryviz::vis {

namespace {

bool has_both_signs(std::span<const float> values) {
    bool negative = false, positive = false;
    for (float v : values) {
        if (!std::isfinite(v)) continue;
        negative = negative || v < 0.0f;
        positive = positive || v > 0.0f;
    }
    return negative && positive;
}

}  // namespace

ElementData displayed_data(const Scene& scene, const MeshGeometry& geometry) {
    if (!scene.data) return {};
    check_element_count(*scene.data, geometry.topology);
    if (scene.average_to_vertices) return average_to_vertices(*scene.data, *scene.mesh, geometry.topology);
    return *scene.data;
}

DataColoring data_coloring(const Scene& scene, const ElementData& displayed) {
    DataColoring c;
    const std::span<const float> values(displayed.values);
    const bool signed_data = has_both_signs(values);
    RangeSpec spec;
    if (scene.range) {
        spec = *scene.range;
    } else if (signed_data) {
        spec = parse_range_spec("percentile:95");
    }
    c.computed = compute_range(spec, values);
    c.range = c.computed.range;
    if (!scene.range && displayed.magnitude > 0.0) {
        // Rounding noise around zero (element_data.hpp, magnitude) is shown as zero.
        float largest = 0.0f;
        for (float v : values) {
            if (std::isfinite(v)) largest = std::max(largest, std::fabs(v));
        }
        if (largest <= 1e-6 * displayed.magnitude) {
            const float m = static_cast<float>(displayed.magnitude);
            c.range = {-m, m};
            c.computed.range = c.range;
            c.computed.fallback = true;
        }
    }
    const std::string name = !scene.colormap.empty()                     ? scene.colormap
                             : (c.range.lo < 0.0f && c.range.hi > 0.0f) ? "coolwarm"
                                                                         : "viridis";
    c.map = &colormap_by_name(name);
    return c;
}

}  // namespace baryviz::vis
