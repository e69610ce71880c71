// `baryviz report -o DIR [--size N] [--threads N] [--pdf]`: the thesis's companion. DIR/index.html walks
// the thesis section by section -- the formula, what the listing does, the functor and GLSL files
// that implement it (read from the mode table, src/vis/render.cpp), the figure the reference
// pipeline renders now (DIR/fig/*.png, each captioned with the `baryviz render` command that makes
// it), the corrections where the thesis is wrong, and known answers measured now (report_numbers.cpp),
// with the convergence plots drawn by the report itself (DIR/*.svg).
//
// The page is self-contained and works offline: no script or style from the net; one inline
// script marks <body data-images-loaded="N"> once all N images have loaded with a natural width
// (tests/cli/test_report.cpp reads it back through headless Chromium). Everything printed is
// deterministic (report.hpp): two runs write the same bytes, whatever --threads.
//
// --pdf also prints the page to DIR/report.pdf with Debian's headless Chromium (browser.hpp:
// /usr/bin/chromium or $BARYVIZ_CHROMIUM; killed after kPdfTimeoutSeconds; written atomically).
// The page's print style (@media print in kStyle) fits A4, starts every section on a new page
// and keeps figures, table rows, formulas and corrections whole. Without an executable Chromium
// --pdf fails at once, in one line, before anything is written (the figures take minutes to
// render; a run that cannot finish what was asked does not start). The PDF is not byte-reproducible
// (Chromium dates it); the HTML, figures and plots are.
#include "args.hpp"
#include "browser.hpp"
#include "commands.hpp"
#include "gallery_figures.hpp"
#include "render_command.hpp"
#include "report.hpp"

#include "baryviz/image/png.hpp"
#include "baryviz/util/atomic_file.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/util/message.hpp"
#include "baryviz/util/number_text.hpp"
#include "baryviz/vis/scene.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace baryviz::cli {

namespace {

namespace fs = std::filesystem;
using namespace report;

// One image: its file under DIR/fig/ and the `baryviz render` options that make it (besides the
// size, the background and -o, which the report adds).
struct Figure {
    std::string file;
    std::string options;
    std::string caption;
};

// One section of the page.
struct Section {
    std::string id;
    std::string number;  // the thesis's section number(s), or the report's own for the additions
    std::string title;
    std::vector<std::string> modes;    // the modes that implement it (the mode table has their files)
    std::vector<std::string> library;  // headers of the geometry library that compute the quantity
    std::string formula;               // HTML
    std::string listing;               // HTML: what the listing does (or the text, where none)
    std::string corrections;           // HTML; empty where the thesis is right
    std::vector<Figure> figures;
};

// The functor header of a mode: include/baryviz/vis/shaders/<mode>.hpp with '-' as '_' (the
// convention scene.hpp states for every mode but the debug ones, which share debug.hpp).
std::string functor_header(const vis::RenderMode& mode) {
    std::string stem(mode.name);
    for (char& c : stem) c = c == '-' ? '_' : c;
    return "include/baryviz/vis/shaders/" + stem + ".hpp";
}

std::vector<std::string> glsl_files(const vis::RenderMode& mode) {
    std::vector<std::string> out;
    for (std::string_view f : {mode.glsl.vertex, mode.glsl.geometry, mode.glsl.fragment, mode.glsl.varyings_file}) {
        if (!f.empty()) out.push_back("src/gl/shaders/" + std::string(f));
    }
    return out;
}

std::string num(double v) { return number_text(v); }

// A table row of cells already HTML.
std::string row(std::initializer_list<std::string> cells, const char* tag = "td") {
    std::string s = "<tr>";
    for (const std::string& c : cells) s += std::string("<") + tag + ">" + c + "</" + tag + ">";
    return s + "</tr>\n";
}

const char* kListing5Negative = "return vec4(interpolation(red, green, val/min_gc)/(mean_negative_gc/5), 1.0);";

std::vector<Section> sections() {
    std::vector<Section> s;

    s.push_back({"phong", "1.3", "Lighting: the Phong model", {"phong"}, {},
                 "<var>I</var> = <var>I</var><sub>e</sub> + &rho;<sub>a</sub>&middot;<var>I</var><sub>A</sub> + "
                 "&sum;<sub><var>j</var>=1..<var>n</var></sub> (&rho;<sub>d</sub>&middot;cos&thinsp;&phi;<sub><var>j</var></sub> + "
                 "&rho;<sub>s</sub>&middot;cos<sup><var>k</var></sup>&thinsp;&alpha;<sub><var>j</var></sub>)&middot;<var>I</var><sub><var>j</var></sub>, "
                 "&nbsp; <var>r</var> = 2<var>n</var>&lang;<var>n</var>, <var>l</var> &minus; <var>p</var>&rang; &minus; (<var>l</var> &minus; <var>p</var>)",
                 "No listing. The fragment shader evaluates the model per pixel with the interpolated normal: "
                 "emission, ambient, and for each of two lights the diffuse cosine and the specular cosine of the "
                 "reflected light against the view direction. cos<sup><var>k</var></sup> is an integer power by "
                 "repeated multiplication (no <code>pow</code>), so the reference is bit-reproducible.",
                 "",
                 {{"phong-torus.png", "--shape torus:1,0.4,32,16 --view tilted --mode phong", "phong on the torus"}},
                 });
    s.push_back({"interpolate", "1.4", "Linear interpolation", {"interpolate"}, {},
                 "<var>n</var> = <var>n</var><sub>1</sub> + <var>t</var>(<var>n</var><sub>2</sub> &minus; <var>n</var><sub>1</sub>); "
                 "on a triangle <var>f</var>(<var>p</var>) = &lambda;<sub>1</sub><var>f</var><sub>1</sub> + "
                 "&lambda;<sub>2</sub><var>f</var><sub>2</sub> + &lambda;<sub>3</sub><var>f</var><sub>3</sub> (1.1)",
                 "No listing. Without data each vertex's colour is its normal, interpolated with the barycentric "
                 "coordinates (perspective-correct, GL 4.6 &sect;14.6.1); with data the value is interpolated and "
                 "the colour map applied per pixel.",
                 "",
                 {{"interpolate-icosphere.png", "--shape icosphere:2 --mode interpolate", "interpolate: normals as colours"},
                  {"interpolate-z-torus.png", "--shape torus:1,0.4,32,16 --view tilted --mode interpolate --data z --isolines 8 --colorbar",
                   "interpolate --data z: a linear function, reproduced exactly, with isolines"}},
                 });
    s.push_back({"flat", "1.5", "Flat shading", {"flat"}, {},
                 "lighting at <var>p</var> = (<var>p</var><sub>1</sub> + <var>p</var><sub>2</sub> + <var>p</var><sub>3</sub>)/3 with "
                 "<var>n</var> = (<var>p</var><sub>2</sub> &minus; <var>p</var><sub>1</sub>) &times; (<var>p</var><sub>3</sub> &minus; <var>p</var><sub>1</sub>), normalised",
                 "No listing. A geometry stage computes the face normal and the Phong colour at the centroid once "
                 "per triangle and emits it as a flat output.",
                 "",
                 {{"flat-icosphere.png", "--shape icosphere:2 --mode flat", "flat on icosphere:2"}},
                 });
    s.push_back({"gouraud", "1.6", "Gouraud shading", {"gouraud"}, {},
                 "<var>c</var> = &mu;<sub>1</sub><var>c</var><sub>1</sub> + &mu;<sub>2</sub><var>c</var><sub>2</sub> + "
                 "&mu;<sub>3</sub><var>c</var><sub>3</sub>, <var>c</var><sub><var>i</var></sub> the Phong colour at <var>p</var><sub><var>i</var></sub> with <var>n</var><sub><var>i</var></sub>",
                 "No listing. The vertex shader lights each vertex with its (angle-weighted) normal; the colours are "
                 "interpolated.",
                 "",
                 {{"gouraud-icosphere.png", "--shape icosphere:2 --mode gouraud", "gouraud on icosphere:2"}},
                 });

    s.push_back({"angle-defect", "2.1 (thesis 1.7)", "Gaussian curvature as the angle defect", {"curvature-constant"},
                 {"include/baryviz/geometry/gaussian_curvature.hpp", "include/baryviz/geometry/curvature.hpp"},
                 "<var>K</var>(<var>V</var>) = 2&pi; &minus; &sum;<sub><var>i</var></sub> &theta;<sub><var>i</var></sub> "
                 "= &int;<sub><var>S</var>(<var>V</var>)</sub> <var>K</var> d<var>A</var>; at a boundary vertex "
                 "&pi; &minus; &sum; &theta;<sub><var>i</var></sub> (geodesic curvature); &sum;<sub><var>V</var></sub> "
                 "<var>K</var>(<var>V</var>) = 2&pi;&chi; (Gauss&ndash;Bonnet)",
                 "No listing. The corner angles come from atan2(|<var>u</var>&times;<var>v</var>|, <var>u</var>&middot;<var>v</var>) "
                 "(accurate near 0 and &pi;; the project's reproducible atan2); the defect is summed per vertex in "
                 "face order. The figure paints the integrated value on each vertex's region.",
                 "The thesis defines only the interior case. At a boundary vertex 2&pi; &minus; &sum;&theta; is not a "
                 "curvature; the library uses &pi; &minus; &sum;&theta;, which makes Gauss&ndash;Bonnet exact on open "
                 "meshes (the cylinder, the saddle and the fan below) and draws those vertices as no data.",
                 {{"angle-defect-bumpy.png", "--shape bumpy-sphere:3,0.15 --mode curvature-constant --data angle-defect --colorbar",
                   "curvature-constant --data angle-defect on the bumpy sphere"}},
                 });
    s.push_back({"vertex-areas", "2.2 (thesis 3.3.1, listing 6)", "Vertex areas: barycentric, Voronoi, mixed", {"area-cells"},
                 {"include/baryviz/geometry/vertex_areas.hpp"},
                 "per triangle <var>T</var> = [<var>P</var>, <var>Q</var>, <var>R</var>], the part of <var>P</var>: barycentric "
                 "<var>A</var><sub><var>T</var></sub>/3; Voronoi &frac18;(|<var>PR</var>|&sup2; cot&thinsp;&ang;<var>Q</var> + "
                 "|<var>PQ</var>|&sup2; cot&thinsp;&ang;<var>R</var>); mixed: Voronoi if <var>T</var> is not obtuse, else "
                 "<var>A</var><sub><var>T</var></sub>/2 at the obtuse corner and <var>A</var><sub><var>T</var></sub>/4 at the others",
                 "Listing 6 (Meyer et al.) builds <var>A</var><sub>Mixed</sub> triangle by triangle: "
                 "<code>If x is obtuse: A_Mixed += area(T)/2</code>. Mode area-cells paints each vertex's cell "
                 "of the chosen type (<code>--area</code>), cell borders black and triangle edges white.",
                 "The Voronoi formula is the cell's area only on a non-obtuse triangle (the thesis says so); on an "
                 "obtuse one it goes negative at the acute corners, which the Voronoi sums below show. The region "
                 "modes paint barycentric thirds (the max diagram), while <var>K</var> and <var>H</var> divide by "
                 "<var>A</var><sub>Mixed</sub>.",
                 {{"area-fan-barycentric.png", "--shape fan --unlit --mode area-cells --borders --area barycentric",
                   "barycentric cells on the fan"},
                  {"area-fan-voronoi.png", "--shape fan --unlit --mode area-cells --borders --area voronoi", "Voronoi cells on the fan"},
                  {"area-fan-mixed.png", "--shape fan --unlit --mode area-cells --borders --area mixed", "mixed cells on the fan"}},
                 });
    s.push_back({"edge-mean", "2.3 (thesis 1.8)", "Mean curvature per edge", {"edge-regions", "curvature-gouraud"},
                 {"include/baryviz/geometry/mean_curvature.hpp"},
                 "<var>H</var>(<var>E</var>) = &theta;<sub><var>E</var></sub>&middot;|<var>E</var>|/2, &nbsp; "
                 "<var>H</var>(<var>V</var>) = &frac12; &sum;<sub><var>i</var></sub> <var>H</var>(<var>E</var><sub><var>i</var></sub>), "
                 "&nbsp; <var>H</var> = <var>H</var>(<var>V</var>)/<var>A</var><sub>Mixed</sub>(<var>V</var>); "
                 "&theta;<sub><var>E</var></sub> = atan2((<var>n</var><sub>1</sub>&times;<var>n</var><sub>2</sub>)&middot;<var>&ecirc;</var>, "
                 "<var>n</var><sub>1</sub>&middot;<var>n</var><sub>2</sub>), signed, positive where convex",
                 "No listing. The first figure shows <var>H</var>(<var>E</var>) where it lives, on each edge's region; "
                 "the second the per-vertex <var>H</var> interpolated.",
                 "The thesis prints <var>H</var>(<var>E</var>) = &theta;<sub><var>E</var></sub>/2. An integrated mean "
                 "curvature is a length: the edge formula (Meyer et al. 2003 &sect;5.2, Steiner's formula) is "
                 "<var>H</var>(<var>E</var>) = &theta;<sub><var>E</var></sub>&middot;|<var>E</var>|/2. The table measures "
                 "both on the open cylinder <var>r</var> = 0.75, where <var>H</var> = 1/(2<var>r</var>): the printed "
                 "formula lacks the factor |<var>E</var>|, so it has the unit of an angle, not of a length, and grows as the "
                 "mesh is refined instead of converging.",
                 {{"edge-mean-torus.png", "--shape torus:1,0.4,32,16 --view tilted --mode edge-regions --data edge-mean --colorbar",
                   "edge-regions --data edge-mean: H(E) on each edge's region"},
                  {"mean-torus.png", "--shape torus:1,0.4,32,16 --view tilted --mode curvature-gouraud --data mean --colorbar",
                   "curvature-gouraud --data mean: H per vertex, interpolated"}},
                 });

    s.push_back({"max-diagram", "3.1", "Max diagram: vertex-based areas", {"max-diagram"}, {},
                 "region of corner <var>i</var> = { <var>p</var> : &lambda;<sub><var>i</var></sub>(<var>p</var>) &gt; "
                 "&lambda;<sub><var>j</var></sub>(<var>p</var>), <var>j</var> &ne; <var>i</var> }: the cell vertex &ndash; "
                 "edge midpoint &ndash; centroid &ndash; edge midpoint, area <var>A</var><sub><var>T</var></sub>/3",
                 "Listing 1 colours each fragment by its largest barycentric coordinate: "
                 "<code>if (Coords.x &gt; Coords.y &amp;&amp; Coords.x &gt; Coords.z) {</code> blue, then green, "
                 "else red; ties fall to the else branch, and the reference breaks them the same way.",
                 "The text says the regions are found from the <em>minimum</em> coordinate (&ldquo;the region farthest "
                 "from a vertex&rdquo;); listing 1 and its figure use the maximum (the nearest corner). The "
                 "implementation follows the listing.",
                 {{"max-diagram-icosphere.png", "--shape icosphere:2 --mode max-diagram", "max-diagram on icosphere:2"}},
                 });
    s.push_back({"vertex-flat", "3.2", "Flat shading per vertex", {"vertex-flat"}, {},
                 "<var>c</var>(<var>p</var>) = <var>c</var><sub><var>i</var></sub> on the max-diagram region of corner "
                 "<var>i</var>, <var>c</var><sub><var>i</var></sub> the Phong colour at <var>p</var><sub><var>i</var></sub> "
                 "with <var>n</var><sub><var>i</var></sub>",
                 "Listing 2 lights each vertex (<code>vertex_color = get_result_color_lighting(...);</code>); listing 3, "
                 "a geometry shader, hands the three colours to every fragment as <code>wedge_color[3]</code> with "
                 "<code>coords</code> = (1,0,0), (0,1,0), (0,0,1) at the corners; listing 4 picks the wedge colour of "
                 "the largest coordinate.",
                 "Listing 3 sets <code>wedge_color</code> only before the first <code>EmitVertex()</code>. After each "
                 "call every output is undefined (GLSL 4.60, &sect;8.13 Geometry Shader Functions), so the second and "
                 "third vertex carry undefined colours; the twin (src/gl/shaders/wedge.geom.glsl) writes them before "
                 "every <code>EmitVertex()</code>, as <code>flat</code> outputs.",
                 {{"vertex-flat-icosphere.png", "--shape icosphere:2 --mode vertex-flat", "vertex-flat on icosphere:2"},
                  {"vertex-flat-torus.png", "--shape torus:1,0.4,32,16 --view tilted --mode vertex-flat", "vertex-flat on the torus"}},
                 });
    s.push_back({"averaging", "3.3, 3.3.1", "Gaussian curvature per vertex, local averaging regions", {"curvature-constant", "area-cells"},
                 {"include/baryviz/geometry/curvature.hpp", "include/baryviz/geometry/vertex_areas.hpp"},
                 "<var>K</var>(<var>V</var>) = (2&pi; &minus; &sum;<sub><var>j</var></sub> &theta;<sub><var>j</var></sub>) / "
                 "<var>A</var><sub>Mixed</sub>(<var>V</var>)",
                 "No listing of its own (listing 6 gives <var>A</var><sub>Mixed</sub>). On the icosahedron, all "
                 "triangles equilateral, the three kinds of cell coincide (the thesis's figure 12, right). The table "
                 "measures <var>K</var> on the sphere of radius <var>r</var> = 2.5 against 1/<var>r</var>&sup2; = 0.16.",
                 "",
                 {{"cells-icosahedron.png", "--shape icosphere:0 --view tilted --mode area-cells --borders --area mixed",
                   "mixed cells on the icosahedron"},
                  {"gaussian-bumpy.png", "--shape bumpy-sphere:3,0.15 --mode curvature-constant --data gaussian --colorbar",
                   "curvature-constant: K per vertex region"}},
                 });
    s.push_back({"constant", "3.4", "Constant Gaussian curvature per vertex", {"curvature-constant"}, {},
                 "<var>c</var>(<var>p</var>) = map(<var>K</var>(<var>V</var><sub><var>i</var></sub>)) on the max-diagram "
                 "region of corner <var>i</var>",
                 "Listing 5 maps each vertex's curvature to a colour in the vertex shader; the region stages of "
                 "listings 3&ndash;4 then paint it constant over the vertex's region. The reference passes the "
                 "<em>values</em> to the fragment and maps there, so a region has exactly one colour of the map.",
                 "",
                 {{"constant-torus.png", "--shape torus:1,0.4,32,16 --view tilted --mode curvature-constant --colorbar",
                   "curvature-constant on the torus (coolwarm, percentile range)"}},
                 });
    s.push_back({"gouraud-curvature", "3.5", "Gouraud Gaussian curvature, and listing 5's route", {"curvature-gouraud"}, {},
                 "<var>K</var>(<var>p</var>) = &sum; &lambda;<sub><var>i</var></sub> <var>K</var>(<var>V</var><sub><var>i</var></sub>), "
                 "colour = map(<var>K</var>(<var>p</var>)) (value route); or &sum; &lambda;<sub><var>i</var></sub> "
                 "map(<var>K</var>(<var>V</var><sub><var>i</var></sub>)) (listing 5's colour route)",
                 std::string("Listing 5 computes the colour per vertex, red&ndash;green for negative and green&ndash;blue "
                             "for positive curvature, and lets the rasterizer interpolate it: <code>") +
                     kListing5Negative +
                     "</code>. <code>--interpolate colour</code> keeps that route; the default interpolates the "
                     "value and maps per pixel, so every pixel is a colour of the map.",
                 "Listing 5's negative branch, <code>interpolation(red, green, val/min_gc)</code>, puts green at the "
                 "minimum and red just below 0, so colours jump at 0 (its comment says red to green; the thesis ramp, "
                 "<code>--colormap thesis</code>, follows the comment). It then divides the colour by a fifth of the "
                 "mean (<code>mean_negative_gc/5</code>), which leaves [0, 1], flips sign for a negative mean and is "
                 "undefined for a zero one; the ramp drops it (include/baryviz/vis/colormap.hpp).",
                 {{"gouraud-value-thesis.png",
                   "--shape torus:1,0.4,12,8 --view tilted --mode curvature-gouraud --colormap thesis --range min-max --unlit --colorbar",
                   "value route on a coarse torus, thesis ramp, min-max, unlit: every pixel a colour of the ramp"},
                  {"gouraud-colour-thesis.png",
                   "--shape torus:1,0.4,12,8 --view tilted --mode curvature-gouraud --interpolate colour --colormap thesis --range min-max --unlit --colorbar",
                   "listing 5's colour route, same ramp and range: vertex colours interpolated (here close to the value route: "
                   "each triangle spans a short stretch of the ramp)"}},
                 });
    s.push_back({"comparison", "3.5.1", "Comparison: constant vs Gouraud Gaussian curvature", {"curvature-constant", "curvature-gouraud"}, {},
                 "the same <var>K</var>(<var>V</var>), map and range; constant per region vs interpolated",
                 "The thesis's TODO. On the bumpy sphere the regions show the mesh's vertices; the interpolated "
                 "value shows the field. The third panel is listing 5's colour route with the thesis ramp.",
                 "",
                 {{"cmp-constant.png", "--shape bumpy-sphere:3,0.15 --mode curvature-constant --colormap thesis --range min-max --colorbar",
                   "curvature-constant, thesis ramp"},
                  {"cmp-gouraud.png", "--shape bumpy-sphere:3,0.15 --mode curvature-gouraud --colormap thesis --range min-max --colorbar",
                   "curvature-gouraud (value route)"},
                  {"cmp-gouraud-colour.png",
                   "--shape bumpy-sphere:3,0.15 --mode curvature-gouraud --interpolate colour --colormap thesis --range min-max --colorbar",
                   "curvature-gouraud --interpolate colour"}},
                 });

    s.push_back({"edge-data", "4 (this project)", "Edge and face data where they live", {"edge-regions", "edge-linear", "face-flat"}, {},
                 "edge regions: <var>f</var>(<var>p</var>) = <var>f</var><sub><var>e</var></sub> for the edge opposite the "
                 "smallest &lambda;; Crouzeix&ndash;Raviart: <var>f</var>(<var>p</var>) = &sum;<sub><var>e</var></sub> "
                 "<var>f</var><sub><var>e</var></sub>&middot;(1 &minus; 2&lambda;<sub>opp(<var>e</var>)</sub>); face data "
                 "constant per triangle",
                 "No listing: the abstract's programme (data on vertices <em>and edges</em>) carried out. The signed "
                 "dihedral angle &theta;<sub><var>E</var></sub> on its edge regions and as the nonconforming linear "
                 "interpolant through the edge midpoints; triangle areas flat per face.",
                 "",
                 {{"edge-regions-bumpy.png", "--shape bumpy-sphere:3,0.15 --mode edge-regions --data dihedral --colorbar",
                   "edge-regions --data dihedral"},
                  {"edge-linear-bumpy.png", "--shape bumpy-sphere:3,0.15 --mode edge-linear --data dihedral --colorbar",
                   "edge-linear --data dihedral"},
                  {"face-flat-bumpy.png", "--shape bumpy-sphere:3,0.15 --mode face-flat --data area --wireframe --colorbar",
                   "face-flat --data area"}},
                 });
    return s;
}

// The known answers of the sections that have some, measured now.
void write_numbers(const Section& section, int threads, std::ostream& html) {
    if (section.id == "angle-defect") {
        html << "<p>Gauss&ndash;Bonnet on the built-in shapes: the sum of the angle defects against "
                "2&pi;&chi;.</p>\n<table>\n"
             << row({"shape", "V", "F", "boundary V", "&chi;", "&sum; <var>K</var>(<var>V</var>)", "2&pi;&chi;", "difference"}, "th");
        for (const GaussBonnetRow& r : gauss_bonnet_rows(threads)) {
            html << row({"<code>" + html_escape(r.shape) + "</code>", std::to_string(r.vertices), std::to_string(r.faces),
                         std::to_string(r.boundary_vertices), std::to_string(r.euler), num(r.total), num(r.expected),
                         num(r.total - r.expected)});
        }
        html << "</table>\n";
    } else if (section.id == "vertex-areas") {
        html << "<p>&sum;<sub><var>V</var></sub> <var>A</var>(<var>V</var>) against the surface area "
                "&sum;<sub><var>T</var></sub> <var>A</var><sub><var>T</var></sub>, and the smallest <var>A</var>(<var>V</var>).</p>\n"
                "<table>\n"
             << row({"shape", "&sum; A<sub>T</sub>", "barycentric &sum;", "Voronoi &sum;", "mixed &sum;", "barycentric min",
                     "Voronoi min", "mixed min"},
                    "th");
        for (const char* shape : {"fan", "icosphere:2", "torus:1,0.4,32,16", "saddle:12", "cube:3"}) {
            const AreaRow r = area_row(shape, threads);
            html << row({"<code>" + std::string(shape) + "</code>", num(r.faces_total), num(r.barycentric), num(r.voronoi),
                         num(r.mixed), num(r.barycentric_min), num(r.voronoi_min), num(r.mixed_min)});
        }
        html << "</table>\n";
    } else if (section.id == "edge-mean") {
        html << "<p>Open cylinder <var>r</var> = 0.75, height 2, segments/2 rings: <var>H</var> at the interior vertices "
                "(min..max) with each edge formula; exact 1/(2<var>r</var>) = 0.666667.</p>\n<table>\n"
             << row({"segments", "&theta;<sub>E</sub>&middot;|E|/2 (this project)", "&theta;<sub>E</sub>/2 (as printed)"}, "th");
        for (int segments : {32, 64, 128}) {
            const EdgeFormulaRow r = edge_formula_row(0.75, segments, threads);
            html << row({std::to_string(segments), num(r.ours_min) + " .. " + num(r.ours_max),
                         num(r.thesis_min) + " .. " + num(r.thesis_max)});
        }
        html << "</table>\n";
    } else if (section.id == "averaging") {
        const double radius = 2.5;
        html << "<p>Icosphere scaled to <var>r</var> = 2.5: <var>K</var> (mixed area) over the vertices against "
                "1/<var>r</var>&sup2; = 0.16, and the largest relative error |<var>K</var><var>r</var>&sup2; &minus; 1| for each area. "
                "Barycentric areas do not converge pointwise: the icosphere's triangles differ in size, so "
                "<var>A</var><sub><var>T</var></sub>/3 is not a vertex's share of the sphere. Voronoi equals mixed: "
                "no icosphere triangle is obtuse.</p>\n<table>\n"
             << row({"level", "V", "K min", "K max", "mixed: max |Kr&sup2;&minus;1|", "Voronoi", "barycentric"}, "th");
        for (const SphereRow& r : sphere_rows(radius, 1, 5, threads)) {
            html << row({std::to_string(r.level), std::to_string(r.vertices), num(r.k_min), num(r.k_max), num(r.k_mixed),
                         num(r.k_voronoi), num(r.k_barycentric)});
        }
        html << "</table>\n";
    }
}

void write_figure(const fs::path& dir, const Figure& fig, int size, int threads, std::ostream& html) {
    std::vector<std::string> words = split_words("render " + fig.options);
    words.insert(words.end(), {"--background", "1,1,1", "--size", std::to_string(size) + "x" + std::to_string(size), "-o",
                               fig.file});
    // The printed command, parsed by render's own code: the caption is right by construction.
    const ArgParser parser = parse_render_command(words);
    const vis::RenderMode& mode = vis::render_mode_by_name(option_value(words, "--mode").value_or("flat"));
    const Mesh mesh = render_mesh(parser, threads);
    const vis::MeshGeometry geometry = vis::build_mesh_geometry(mesh, threads);
    vis::Scene scene = render_scene(parser, mode, mesh, geometry);
    scene.state.threads = threads;  // changes nothing but the speed
    const ImageRGBA8 image = vis::render_image(scene, mode);
    write_png((dir / "fig" / fig.file).string(), image);
    std::string command = "baryviz";
    for (const std::string& w : words) command += " " + w;
    html << "<figure><img src=\"fig/" << html_escape(fig.file) << "\" width=\"" << image.width << "\" height=\""
         << image.height << "\" alt=\"" << html_escape(fig.caption) << "\"><figcaption>" << html_escape(fig.caption)
         << "<br><code>" << html_escape(command) << "</code></figcaption></figure>\n";
}

void write_implementation(const Section& section, std::ostream& html) {
    html << "<div class=\"impl\"><b>Implemented by</b><ul>\n";
    for (const std::string& name : section.modes) {
        const vis::RenderMode& mode = vis::render_mode_by_name(name);
        html << "<li>mode <code>" << html_escape(name) << "</code> (" << html_escape(std::string(mode.citation))
             << "): functors " << html_escape(std::string(mode.functors)) << " in <code class=\"functor\">"
             << html_escape(functor_header(mode)) << "</code>; GLSL twin";
        for (const std::string& file : glsl_files(mode)) html << " <code class=\"glsl\">" << html_escape(file) << "</code>";
        html << "</li>\n";
    }
    for (const std::string& header : section.library) {
        html << "<li>geometry library: <code class=\"library\">" << html_escape(header) << "</code></li>\n";
    }
    html << "</ul></div>\n";
}

const char* kStyle =
    "body{font-family:sans-serif;margin:24px auto;max-width:1150px;padding:0 16px;background:#fafafa;color:#222;line-height:1.45}\n"
    "h1{font-size:24px}h2{font-size:19px;margin-top:40px;border-bottom:1px solid #ccc;padding-bottom:4px}\n"
    "section{margin-bottom:28px}\n"
    ".formula{font-family:'DejaVu Serif',serif;font-size:16px;background:#fff;border-left:4px solid #4a7;padding:8px 12px;margin:10px 0}\n"
    ".correction{background:#fff4e5;border-left:4px solid #e80;padding:8px 12px;margin:10px 0}\n"
    ".impl{font-size:13px}.impl ul{margin:4px 0}\n"
    ".row{display:flex;flex-wrap:wrap;gap:14px;margin:10px 0}\n"
    "figure{margin:0;max-width:100%}figure img{display:block;border:1px solid #ccc;max-width:100%;height:auto}\n"
    "figcaption{font-size:12px;margin-top:4px;max-width:360px}\n"
    "code{font-size:12px;color:#444}figcaption code{font-size:10px;color:#666;overflow-wrap:anywhere}\n"
    "table{border-collapse:collapse;font-size:13px;margin:8px 0;background:#fff}"
    "td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}th{background:#eee}td:first-child,th:first-child{text-align:left}\n"
    "nav ol{columns:2;font-size:14px}\n"
    // Print (and --pdf): A4 with 12 mm margins (186 mm = about 700 CSS px of text width), every
    // section from a new page, nothing that reads as a unit split across pages; two figures a
    // row (shrunk to fit), the convergence plots (SVG) one a row at full width.
    "@page{size:A4;margin:12mm}\n"
    "@media print{body{margin:0;max-width:none;padding:0;background:#fff;font-size:11pt}"
    "section.technique,section.appendix{break-before:page}"
    "h2{margin-top:0;break-after:avoid}"
    "figure,table,tr,.formula,.correction,.impl{break-inside:avoid}"
    ".row{gap:8px}figure{max-width:48%}figure:has(img[src$=\".svg\"]){max-width:100%}figcaption{max-width:none}"
    "nav ol{columns:2}a{color:inherit;text-decoration:none}}\n";

// Marks <body data-images-loaded="N"> once every one of the N images has loaded with a natural
// width, "broken: SRC" naming the first that has not.
const char* kScript =
    "<script>\n"
    "window.addEventListener('load', function () {\n"
    "  var images = document.images, broken = null;\n"
    "  for (var i = 0; i < images.length; ++i) {\n"
    "    if (!images[i].complete || !(images[i].naturalWidth > 0)) { broken = images[i].getAttribute('src'); break; }\n"
    "  }\n"
    "  document.body.setAttribute('data-images-loaded', broken === null ? String(images.length) : 'broken: ' + broken);\n"
    "});\n"
    "</script>\n";

}  // namespace

// How long Chromium may take to print the page (it takes a few seconds).
constexpr int kPdfTimeoutSeconds = 120;

int run_report(int argc, char** argv) {
    ArgParser p("report", "-o DIR [--size N] [--threads N] [--pdf]",
                "Writes DIR/index.html, the thesis's companion: each section's formula, listing, implementing "
                "functor and GLSL files, a figure rendered now, the thesis's corrections and known answers measured "
                "now, with convergence plots (DIR/*.svg). Works offline; deterministic.");
    p.option("-o", "DIR", "output folder (created if needed)");
    p.option("--size", "N", "figure side in pixels", "256");
    p.option("--threads", "N", "worker threads, 0 = all cores (nothing written depends on it)", "0");
    p.flag("--pdf", "also print the page to DIR/report.pdf (A4) with headless Chromium: /usr/bin/chromium "
                    "(Debian: apt-get install chromium) or the binary $BARYVIZ_CHROMIUM names");
    if (!p.parse(argc, argv)) return 0;
    if (!p.has("-o")) throw InputError("-o: required (the output folder)");
    const std::string out = p.get("-o");
    const int size = static_cast<int>(p.get_int("--size", 16, 4096));
    const int threads = static_cast<int>(p.get_int("--threads", 0, 1024));
    if (out.empty()) throw InputError("-o: empty folder name");
    const bool pdf = p.has("--pdf");
    const std::string chromium = chromium_path();
    if (pdf && !is_executable_file(chromium)) {
        throw InputError("report: --pdf needs Debian's chromium (apt-get install chromium) at " + std::string(kDefaultChromium) +
                         ", or BARYVIZ_CHROMIUM naming a Chromium binary; " + quoted_text(chromium) +
                         " is not an executable file (nothing written)");
    }
    std::error_code error;
    if (fs::exists(out, error) && !fs::is_directory(out, error)) {
        throw InputError("-o: cannot create folder " + quoted_text(out) + ": a file of that name exists");
    }
    const fs::path dir(out);
    const fs::path fig = dir / "fig";
    if (fs::exists(fig, error) && !fs::is_directory(fig, error)) {
        throw InputError("-o: cannot create folder " + quoted_text(fig.string()) + ": a file of that name exists");
    }
    fs::create_directories(fig, error);
    if (error) throw InputError("-o: cannot create " + quoted_text(fig.string()) + ": " + error.message());

    const std::vector<Section> all = sections();
    // Every file, checked before the first is written: a directory or FIFO in the way fails now.
    for (const Section& s : all) {
        for (const Figure& f : s.figures) check_output_file("-o", (fig / f.file).string());
    }
    for (const char* name : {"index.html", "convergence-sphere.svg", "convergence-torus.svg"}) {
        check_output_file("-o", (dir / name).string());
    }
    if (pdf) check_output_file("-o", (dir / "report.pdf").string());

    std::ostringstream html;
    html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<title>baryviz: a companion to the thesis</title>\n<style>\n"
         << kStyle << "</style>\n" << kScript << "</head>\n<body>\n"
         << "<h1>A companion to <i>Barycentric Data Visualization for Triangle Meshes</i></h1>\n"
            "<p>The thesis (C. Volpini, 2018) walked section by section: each technique's formula, what its listing "
            "does, the reference functors and GLSL shaders that implement it in baryviz, the figure they render now "
            "(the command under each image makes it), the corrections where the thesis is wrong, and known answers "
            "measured now. Written by <code>baryviz report</code>; every number on this page is deterministic "
            "(no timings), so the page is the same on every run. Section numbers are the thesis's.</p>\n<nav><ol>\n";
    for (const Section& s : all) {
        html << "<li><a href=\"#" << s.id << "\">" << s.number << " " << s.title << "</a></li>\n";
    }
    html << "<li><a href=\"#convergence\">A. Convergence of K and H</a></li>\n"
            "<li><a href=\"#meshlab\">B. Comparison with MeshLab</a></li>\n</ol></nav>\n";

    for (const Section& s : all) {
        html << "<section class=\"technique\" id=\"" << s.id << "\">\n<h2>" << s.number << " " << s.title << "</h2>\n"
             << "<div class=\"formula\">" << s.formula << "</div>\n<p>" << s.listing << "</p>\n";
        if (!s.corrections.empty()) html << "<div class=\"correction\"><b>Correction.</b> " << s.corrections << "</div>\n";
        write_implementation(s, html);
        html << "<div class=\"row\">\n";
        for (const Figure& f : s.figures) write_figure(dir, f, size, threads, html);
        html << "</div>\n";
        write_numbers(s, threads, html);
        html << "</section>\n";
    }

    // A. Convergence: what tests/geometry/test_convergence.cpp asserts, measured and drawn here.
    const std::vector<SphereRow> spheres = sphere_rows(1.0, 1, 6, threads);
    const std::vector<TorusRow> tori = torus_rows(1.0, 0.4, {12, 24, 48, 96}, threads);
    {
        Series k{"K, mixed area", "#c0392b", false, {}}, kb{"K, barycentric area", "#e67e22", true, {}};
        Series he{"H, edge formula", "#2471a3", false, {}}, hc{"H, cotangent Laplacian", "#27ae60", true, {}};
        for (const SphereRow& r : spheres) {
            k.points.emplace_back(r.h, r.k_mixed);
            kb.points.emplace_back(r.h, r.k_barycentric);
            he.points.emplace_back(r.h, r.h_edge);
            // The cotangent H is exact on level 1 by symmetry (rounding noise, ~1e-16): left out
            // of the plot, where it would squash ten decades; the table has it.
            if (r.level > 1) hc.points.emplace_back(r.h, r.h_cotan);
        }
        write_file_atomically((dir / "convergence-sphere.svg").string(),
                              loglog_svg("Unit sphere (icosphere levels 1-6)", "mean edge length h",
                                         "max relative error", {k, he, hc, kb}, 560, 400));
        Series tk{"K", "#c0392b", false, {}}, the{"H, edge formula", "#2471a3", false, {}},
            thc{"H, cotangent Laplacian", "#27ae60", true, {}};
        for (const TorusRow& r : tori) {
            tk.points.emplace_back(r.h, r.k);
            the.points.emplace_back(r.h, r.h_edge);
            thc.points.emplace_back(r.h, r.h_cotan);
        }
        write_file_atomically((dir / "convergence-torus.svg").string(),
                              loglog_svg("Torus R = 1, r = 0.4 (2n x n grids)", "mean edge length h", "max absolute error",
                                         {tk, the, thc}, 560, 400));
    }
    html << "<section class=\"appendix\" id=\"convergence\">\n<h2>A. Convergence of K and H</h2>\n"
            "<p>Pointwise error against the smooth surface over refinements, the measurement "
            "tests/geometry/test_convergence.cpp asserts (order h&sup2;: the error falls about 4&times; per halving "
            "of h). Sphere: relative error |<var>K</var> &minus; 1|, |<var>H</var> &minus; 1| at every vertex, the "
            "largest; torus: absolute error against <var>K</var> = cos&thinsp;<var>v</var> / (<var>r</var>(<var>R</var> + "
            "<var>r</var>&thinsp;cos&thinsp;<var>v</var>)) and <var>H</var> = (<var>R</var> + 2<var>r</var>&thinsp;cos&thinsp;<var>v</var>) / "
            "(2<var>r</var>(<var>R</var> + <var>r</var>&thinsp;cos&thinsp;<var>v</var>)), the largest. The cotangent "
            "<var>H</var> is exact on icosphere level 1 by symmetry (rounding only): the table has it, the plot leaves it out.</p>\n"
            "<div class=\"row\"><figure><img src=\"convergence-sphere.svg\" width=\"560\" height=\"400\" alt=\"sphere convergence\">"
            "<figcaption>Sphere: K with mixed and barycentric areas, H two ways.</figcaption></figure>\n"
            "<figure><img src=\"convergence-torus.svg\" width=\"560\" height=\"400\" alt=\"torus convergence\">"
            "<figcaption>Torus: K and H two ways.</figcaption></figure></div>\n<table>\n"
         << row({"icosphere level", "V", "h", "K mixed", "K barycentric", "H edge", "H cotan"}, "th");
    for (const SphereRow& r : spheres) {
        html << row({std::to_string(r.level), std::to_string(r.vertices), num(r.h), num(r.k_mixed), num(r.k_barycentric),
                     num(r.h_edge), num(r.h_cotan)});
    }
    html << "</table>\n<table>\n" << row({"torus grid", "V", "h", "K", "H edge", "H cotan"}, "th");
    for (const TorusRow& r : tori) {
        html << row({std::to_string(2 * r.n) + "&times;" + std::to_string(r.n), std::to_string(r.vertices), num(r.h),
                     num(r.k), num(r.h_edge), num(r.h_cotan)});
    }
    html << "</table>\n<p>Successive ratios (error at h over error at h/2):</p>\n<table>\n"
         << row({"step", "sphere K", "sphere H edge", "torus K", "torus H edge"}, "th");
    for (std::size_t i = 1; i < std::max(spheres.size(), tori.size()); ++i) {
        auto ratio = [](double a, double b) { return b > 0.0 ? fixed_text(a / b, 2) : std::string("-"); };
        const bool s = i < spheres.size(), t = i < tori.size();
        html << row({std::to_string(i) + " &rarr; " + std::to_string(i + 1),
                     s ? ratio(spheres[i - 1].k_mixed, spheres[i].k_mixed) : "", s ? ratio(spheres[i - 1].h_edge, spheres[i].h_edge) : "",
                     t ? ratio(tori[i - 1].k, tori[i].k) : "", t ? ratio(tori[i - 1].h_edge, tori[i].h_edge) : ""});
    }
    html << "</table>\n</section>\n";

    html << "<section class=\"appendix\" id=\"meshlab\">\n<h2>B. Comparison with MeshLab</h2>\n"
            "<p>The thesis's section 4 left &ldquo;tables comparison with meshlab&rdquo; as a TODO. That comparison "
            "needs MeshLab itself (<code>meshlabserver</code>), which this binary does not run, so it is not "
            "measured here: <code>bench/meshlab_compare.py</code> in the source tree runs MeshLab's Discrete "
            "Curvatures filter and <code>baryviz curvature</code> on the same meshes, and its table, with every "
            "systematic difference explained (MeshLab's float32 arithmetic, its boundary term), is "
            "<code>bench/RESULTS-meshlab.md</code>.</p>\n</section>\n";
    html << "</body>\n</html>\n";
    const std::string index = (dir / "index.html").string();
    write_file_atomically(index, html.str());
    std::printf("wrote %s\n", index.c_str());
    if (pdf) {
        const std::string file = (dir / "report.pdf").string();
        std::fflush(stdout);
        print_to_pdf(chromium, index, file, kPdfTimeoutSeconds);
        std::printf("wrote %s\n", file.c_str());
    }
    return 0;
}

}  // namespace baryviz::cli
