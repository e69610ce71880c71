#pragma once
// `baryviz view`'s D key (view.cpp): the quantities a mode can show and the data the viewer
// builds for the one the key picked. Header-only, with no OpenGL and no argument parser in it, so
// that tests/gl/test_viewer.cpp runs the very code the key runs.
//
// The data of a picked quantity keep the command line's --boundary and --area, as
// apply_scene_options (scene_options.cpp) gives them to the first quantity: cycling with D never
// changes the vertex area the curvature is divided by (thesis 3.3.1) or whether boundary vertices
// are painted (builtin_data.hpp).
//
// What it does NOT do: parse or check the flags (apply_scene_options has already refused a bad
// --boundary or --area when the viewer asks), or choose a colour map.
#include "baryviz/vis/builtin_data.hpp"
#include "baryviz/vis/scene.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace baryviz::cli {

// What the command line says about every quantity's data.
struct ViewDataOptions {
    vis::BoundaryPolicy boundary = vis::BoundaryPolicy::no_data;
    VertexAreaType area = VertexAreaType::mixed;
};

// --boundary's text (already checked: "show" or "no-data") and the scene's --area.
inline ViewDataOptions view_data_options(std::string_view boundary_flag, VertexAreaType area) {
    return {boundary_flag == "show" ? vis::BoundaryPolicy::show : vis::BoundaryPolicy::no_data, area};
}

// The quantities `mode` can show: its default first, then every other built-in on an element it
// accepts (builtin_quantities() order). None for a mode without data.
inline std::vector<std::string> view_quantities(const vis::RenderMode& mode) {
    std::vector<std::string> names;
    if (mode.data == vis::DataUse::none) return names;
    if (!mode.default_data.empty()) names.emplace_back(mode.default_data);
    for (const vis::BuiltinQuantity& q : vis::builtin_quantities()) {
        if ((mode.elements & vis::element_bit(q.element)) && q.name != mode.default_data) names.emplace_back(q.name);
    }
    return names;
}

// The data the viewer shows after the D key has been pressed `presses` times since the mode was
// chosen: quantity presses mod view_quantities(mode).size(), with `options`. `mode` must show data
// (view_quantities non-empty).
inline vis::ElementData view_quantity_data(const vis::MeshGeometry& geometry, const vis::RenderMode& mode,
                                           std::size_t presses, const ViewDataOptions& options) {
    const std::vector<std::string> names = view_quantities(mode);
    return vis::builtin_data(geometry, names.at(presses % names.size()), options.boundary, options.area);
}

}  // namespace baryviz::cli
