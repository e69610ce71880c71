#include "scene_options.hpp"

#include "mesh_input.hpp"

#include "baryviz/util/error.hpp"
#include "baryviz/vis/data_file.hpp"

#include <filesystem>
#include <string>

namespace baryviz::cli {

namespace {

std::string quantity_list() {
    std::string s;
    for (const auto& q : vis::builtin_quantities()) {
        s += "\n        " + std::string(q.name) + " (" + std::string(vis::to_string(q.element)) + "): " + std::string(q.summary);
    }
    return s;
}

std::string colormap_list() {
    std::string s;
    for (std::string_view n : vis::colormap_names()) s += (s.empty() ? "" : ", ") + std::string(n);
    return s;
}

struct DataFileFlag {
    const char* flag;
    vis::Element element;
};
constexpr DataFileFlag kDataFiles[] = {
    {"--vertex-data", vis::Element::vertex},     {"--edge-data", vis::Element::edge},
    {"--halfedge-data", vis::Element::halfedge}, {"--corner-data", vis::Element::corner},
    {"--face-data", vis::Element::face},
};

}  // namespace

void add_scene_options(ArgParser& p) {
    p.option("--data", "Q",
             "the data of a data mode: a built-in quantity, or with a CSV data file the column to read (default: the "
             "mode's, e.g. gaussian for the curvature modes, dihedral for the edge modes, area for face-flat):" +
                 quantity_list());
    p.option("--vertex-data", "FILE", "your own per-vertex values: one number per line, or CSV with a header as "
                                      "'baryviz curvature' writes it (column 'value', or the one --data names)");
    p.option("--edge-data", "FILE", "your own per-edge values, edges numbered as the topology sorts them ((min,max) "
                                    "vertex pairs in lexicographic order)");
    p.option("--halfedge-data", "FILE", "your own per-halfedge values, 3f+i = face f's side opposite its corner i");
    p.option("--corner-data", "FILE", "your own per-corner values, 3f+i = corner i of face f");
    p.option("--face-data", "FILE", "your own per-face values, in the mesh's triangle order");
    p.flag("--average-to-vertices", "average edge/halfedge/corner/face data to the vertices first (the classic route, "
                                    "for comparison; with --mode interpolate)");
    p.option("--interpolate", "value|colour",
             "interpolated modes: interpolate the value and map it per fragment, or map per vertex and interpolate the "
             "colours (the thesis's listing 5 route)",
             "value");
    p.option("--area", "barycentric|voronoi|mixed",
             "the vertex area (thesis 3.3.1): what gaussian, mean, k1, k2 divide by and vertex-area is, and the cells "
             "mode area-cells paints",
             "mixed");
    p.option("--boundary", "no-data|show",
             "curvature at boundary vertices (geodesic, not Gaussian curvature): grey 'no data', or the raw value",
             "no-data");
    p.option("--colormap", "NAME", "auto (coolwarm for a range with both signs, else viridis) or one of: " + colormap_list(),
             "auto");
    p.option("--range", "SPEC",
             "display range: auto (percentile:95 for signed data, else min-max), min-max, symmetric, percentile:P, A:B "
             "(write --range=-1:2 for a negative bound)",
             "auto");
    p.flag("--unlit", "data modes: raw map colours, without the diffuse-light modulation");
    p.flag("--wireframe", "overlay the triangle edges, anti-aliased, of constant pixel width");
    p.option("--wireframe-width", "PX", "wireframe line width in pixels", "1");
    p.option("--wireframe-style", "shader|lines",
             "how the wireframe is drawn (implies --wireframe): shader (default: from the barycentrics' derivatives, "
             "anti-aliased) or lines (the mesh's edges as GL lines of --wireframe-width px over the polygon-offset "
             "surface)");
    p.flag("--points", "draw every vertex as a GL point of --point-size px over the polygon-offset surface");
    p.option("--point-size", "PX", "--points: the point size in pixels, 1 to 64", "5");
    p.option("--blend", "OPACITY",
             "draw the mode at OPACITY in (0, 1] over the Phong-lit surface (blending CONSTANT_ALPHA, "
             "ONE_MINUS_CONSTANT_ALPHA; only the front surface blends), the lines and points at the same opacity");
    p.flag("--borders", "region modes: draw the region borders as lines");
    p.option("--antialias", "on|off", "region modes: blend the colours across region borders over one pixel (off: the "
                                      "thesis's hard max diagram, listings 1 and 4)",
             "on");
    p.option("--isolines", "N", "interpolated data modes: N isolines evenly spaced inside the display range", "0");
    p.flag("--colorbar", "append a legend: the colour map with tick values and the data's histogram");
    add_texture_options(p);  // --texture, --colormap-texture (mesh_input.hpp)
}

std::vector<NamedInput> scene_input_files(const ArgParser& p) {
    std::vector<NamedInput> files;
    for (const DataFileFlag& f : kDataFiles) {
        for (const std::string& path : p.get_all(f.flag)) files.push_back({f.flag, path});
    }
    for (NamedInput& f : texture_input_files(p)) files.push_back(std::move(f));
    return files;
}

void apply_scene_options(const ArgParser& p, const vis::RenderMode& mode, const vis::MeshGeometry& geometry,
                         vis::Scene& scene) {
    const std::string boundary = p.get("--boundary");
    if (boundary != "no-data" && boundary != "show") {
        throw InputError("--boundary: expected no-data or show, got '" + boundary + "'");
    }
    const vis::BoundaryPolicy policy = boundary == "show" ? vis::BoundaryPolicy::show : vis::BoundaryPolicy::no_data;
    const std::string area = p.get("--area");
    if (area != "barycentric" && area != "voronoi" && area != "mixed") {
        throw InputError("--area: expected barycentric, voronoi or mixed, got '" + area + "'");
    }
    scene.area = parse_vertex_area_type(area);

    const DataFileFlag* file = nullptr;
    for (const DataFileFlag& f : kDataFiles) {
        if (!p.has(f.flag)) continue;
        if (file) throw InputError(std::string("give one data file, not both ") + file->flag + " and " + f.flag);
        file = &f;
    }
    if (file) {
        std::error_code ignored;  // a directory or FIFO: one line, not a hang (a missing file: the reader says so)
        if (std::filesystem::exists(p.get(file->flag), ignored)) check_input_file(file->flag, p.get(file->flag));
        LoadLimits limits;
        ShapeLimits unused;
        mesh_limits_from_arguments(p, limits, unused);  // --max-file-bytes bounds data files too
        scene.data = vis::read_element_data_file(p.get(file->flag), file->element, geometry.topology,
                                                 p.has("--data") ? p.get("--data") : "", limits.max_file_bytes);
    } else if (p.has("--data")) {
        scene.data = vis::builtin_data(geometry, p.get("--data"), policy, scene.area);
    } else if (!mode.default_data.empty()) {
        scene.data = vis::builtin_data(geometry, mode.default_data, policy, scene.area);
    }
    scene.average_to_vertices = p.has("--average-to-vertices");

    const std::string route = p.get("--interpolate");
    if (route == "value") {
        scene.interpolation = vis::InterpolationRoute::value;
    } else if (route == "colour" || route == "color") {
        scene.interpolation = vis::InterpolationRoute::color;
    } else {
        throw InputError("--interpolate: expected value or colour, got '" + route + "'");
    }
    const std::string map = p.get("--colormap");
    if (map != "auto") {
        vis::colormap_by_name(map);  // throws, listing the names
        scene.colormap = map;
    }
    const std::string range = p.get("--range");
    if (range != "auto") scene.range = vis::parse_range_spec(range);

    scene.lit = !p.has("--unlit");
    scene.wireframe = p.has("--wireframe");
    scene.wireframe_width = static_cast<float>(p.get_double("--wireframe-width"));
    if (p.has("--wireframe-style")) {
        const std::string style = p.get("--wireframe-style");
        if (style != "shader" && style != "lines") {
            throw InputError("--wireframe-style: expected shader or lines, got '" + style + "'");
        }
        scene.wireframe = style == "shader";
        scene.wireframe_lines = style == "lines";
    }
    scene.points = p.has("--points");
    scene.point_size = static_cast<float>(p.get_double("--point-size"));
    if (p.has("--blend")) scene.blend = static_cast<float>(p.get_double("--blend"));
    scene.borders = p.has("--borders");
    const std::string aa = p.get("--antialias");
    if (aa != "on" && aa != "off") throw InputError("--antialias: expected on or off, got '" + aa + "'");
    scene.antialias = aa == "on";
    scene.isolines = static_cast<int>(p.get_int("--isolines", 0, 1000));
    scene.colorbar = p.has("--colorbar");
    apply_texture_options(p, mode, scene);  // --texture (or the OBJ's map_Kd), --colormap-texture
}

}  // namespace baryviz::cli
