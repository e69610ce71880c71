// `baryviz gallery -o DIR [--meshes DIR]`: every mode on the built-in shapes, on the real mesh
// that ships with baryviz (data/meshes/armadillo.obj, a decimated Stanford Armadillo; see
// data/meshes/README.md) and on the meshes of a folder, and DIR/index.html, a contact sheet that
// lays out the comparisons the thesis left as TODO (§3.2.1, §3.5.1), the edge-data comparison
// its abstract argues for, the averaging regions (§3.3.1, gallery_figures.hpp) and the listings as
// printed beside their corrections (gallery_literal.hpp).
//
// Each image is what one `baryviz render` command makes; the command is printed under it, quoted
// for a POSIX shell where a word needs it.
#include "args.hpp"
#include "commands.hpp"
#include "gallery_figures.hpp"
#include "gallery_literal.hpp"
#include "render_command.hpp"
#include "scene_options.hpp"

#include "baryviz/image/png.hpp"
#include "baryviz/mesh/load.hpp"
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/mesh/topology.hpp"
#include "baryviz/pipeline/sample_pattern.hpp"
#include "baryviz/util/atomic_file.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/util/message.hpp"
#include "baryviz/vis/average_to_vertices.hpp"
#include "baryviz/vis/builtin_data.hpp"
#include "baryviz/vis/scene.hpp"
#include "baryviz/vis/view_pose.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace baryviz::cli {

namespace {

namespace fs = std::filesystem;

// One mesh of the gallery.
struct GalleryMesh {
    std::string slug;      // folder name
    std::string title;     // heading
    std::string file;      // the mesh file as `baryviz render` names it (one word); empty for a shape
    std::string input;     // render's options that give the mesh: "--shape S --view tilted", "--outward"
    std::string note;      // said under the heading
    int scale = 1;         // its images are `scale` times the gallery's --size on a side
    Mesh mesh;
};

// One image: a mode and the `baryviz render` options that make it (besides the mesh, the
// size and the background, which the gallery adds).
struct Shot {
    std::string key;  // file stem, unique per mesh
    std::string mode;
    std::string options;
    std::string caption;
    bool needs_uvs = false;  // drawn only on meshes with texture coordinates (mode texture)
};

// The shots, in the order of the "every mode" grid.
std::vector<Shot> gallery_shots() {
    return {
        {"interpolate", "interpolate", "", "interpolate (1.4): per-vertex colours (the normal) interpolated"},
        {"flat", "flat", "", "flat (1.5): Phong at the centroid, face normal"},
        {"gouraud", "gouraud", "", "gouraud (1.6): Phong per vertex, interpolated"},
        {"phong", "phong", "", "phong (1.3): full Phong model per fragment"},
        {"max-diagram", "max-diagram", "", "max-diagram (3.1, listing 1): corner of the largest coordinate"},
        {"vertex-flat", "vertex-flat", "", "vertex-flat (3.2, listings 2-4): lighting per vertex, constant on its region"},
        {"curvature-constant", "curvature-constant", "--colorbar",
         "curvature-constant (3.4): Gaussian curvature constant per vertex region"},
        {"curvature-gouraud", "curvature-gouraud", "--colorbar",
         "curvature-gouraud (3.5): Gaussian curvature, value interpolated"},
        {"curvature-gouraud-colour", "curvature-gouraud", "--interpolate colour --colorbar",
         "curvature-gouraud --interpolate colour: the thesis's route (listing 5), colours interpolated"},
        {"curvature-constant-mean", "curvature-constant", "--data mean --borders --colorbar",
         "curvature-constant --data mean --borders: mean curvature per vertex region"},
        {"curvature-gouraud-isolines", "curvature-gouraud", "--data mean --wireframe --isolines 8 --colorbar",
         "curvature-gouraud --data mean --isolines 8 --wireframe"},
        {"edge-regions", "edge-regions", "--data dihedral --colorbar",
         "edge-regions: dihedral angle on the region of each edge"},
        {"edge-linear", "edge-linear", "--data dihedral --colorbar",
         "edge-linear: dihedral angle, Crouzeix-Raviart interpolant"},
        {"edge-averaged", "interpolate", "--data dihedral --average-to-vertices --colorbar",
         "interpolate --average-to-vertices: dihedral angle averaged to vertices, then interpolated"},
        {"halfedge-regions", "edge-regions", "--data opposite-angle --borders --colorbar",
         "edge-regions on halfedge data: the angle opposite each side, per face"},
        {"corner-regions", "curvature-constant", "--data angle --borders --colorbar",
         "curvature-constant on corner data: the interior angle of each corner"},
        {"face-flat", "face-flat", "--data area --colorbar", "face-flat: triangle area per face"},
        {"texture", "texture", "", "texture (1.3, GL 4.6 8.14): Phong with rho_d sampled from a 2D texture, the built-in checker",
         true},
        {"phong-lines-points", "phong", "--wireframe-style lines --points --point-size 4",
         "phong with the edges as GL lines (--wireframe-style lines) and the vertices as GL points (--points)"},
        {"curvature-blend", "curvature-gouraud", "--blend 0.6 --colorbar",
         "curvature-gouraud --blend 0.6: the data at 60 % opacity over the Phong-lit surface"},
    };
}

// The comparisons of the contact sheet: a title, what they show, and the shots side by side.
struct Comparison {
    std::string title;
    std::string text;
    std::vector<std::string> keys;
};

std::vector<Comparison> comparisons() {
    return {
        {"Flat per triangle vs Gouraud vs flat per vertex (thesis 3.2.1)",
         "The thesis's comparison left as TODO. Flat shading (1.5) lights each triangle once, with its face normal at "
         "the centroid; Gouraud shading (1.6) lights each vertex with its normal and interpolates the colours; flat "
         "shading per vertex (3.2) lights each vertex the same way but paints the colour constant over the vertex's "
         "max-diagram region, so facets become the dual cells around the vertices.",
         {"flat", "gouraud", "vertex-flat"}},
        {"Constant vs Gouraud Gaussian curvature (thesis 3.5.1)",
         "The thesis's second TODO. The same per-vertex Gaussian curvature K(V)/A_Mixed(V), colour map and range: "
         "constant over each vertex's max-diagram region (3.4), interpolated as a value and mapped per pixel (3.5, "
         "this project's default), and the thesis's own route of listing 5 where each vertex's colour is "
         "interpolated. Boundary vertices carry geodesic, not Gaussian, curvature and are drawn magenta (no data).",
         {"curvature-constant", "curvature-gouraud", "curvature-gouraud-colour"}},
        {"Edge data: regions vs linear vs averaged to vertices",
         "What the abstract argues for: the signed dihedral angle, a quantity that lives on the edges, shown where it "
         "lives -- on the region of the edge opposite each pixel's smallest barycentric coordinate, and as the "
         "Crouzeix-Raviart interpolant through the edge midpoints -- and, for comparison, the classic route that "
         "first averages it to the vertices and then interpolates. All three use the colour range of the edge "
         "values themselves; averaging visibly flattens the extremes.",
         {"edge-regions", "edge-linear", "edge-averaged"}},
    };
}


// A word of a command line as a POSIX shell reads it back: as it is when it has only characters
// no shell treats specially, else in single quotes.
std::string shell_word(const std::string& w) {
    const bool plain = !w.empty() && std::all_of(w.begin(), w.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("_-+=.,:/@%").find(c) != std::string_view::npos;
    });
    if (plain) return w;
    std::string out = "'";
    for (char c : w) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string format_float(float v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", static_cast<double>(v));
    return buffer;
}

// The built-in shapes of the gallery: coarse enough that the regions are visible.
std::vector<GalleryMesh> builtin_meshes(int threads) {
    struct Spec {
        const char* shape;
        bool tilted;
        const char* title;
    };
    const Spec specs[] = {
        {"icosphere:2", false, "Icosphere (level 2)"},
        {"bumpy-sphere:3,0.15", false, "Bumpy sphere"},
        {"torus:1,0.4,32,16", true, "Torus"},
        {"genus2:1", true, "Genus-2 surface (k = 1: coarse enough that flat, Gouraud and vertex-flat differ at 320 px)"},
        {"saddle:12", true, "Saddle z = (x^2 - y^2)/2"},
        {"cylinder:1,2,24,6", true, "Open cylinder"},
        {"cube:3", true, "Cube"},
    };
    std::vector<GalleryMesh> out;
    for (const Spec& s : specs) {
        GalleryMesh m;
        m.slug = std::string(s.shape);
        std::replace_if(m.slug.begin(), m.slug.end(), [](char c) { return c == ':' || c == ',' || c == '.'; }, '_');
        m.title = s.title;
        m.input = std::string("--shape ") + s.shape + (s.tilted ? " --view tilted" : "");
        m.mesh = render_mesh(parse_render_command(split_words("render " + m.input + " -o mesh.png")), threads);
        out.push_back(std::move(m));
    }
    return out;
}

std::vector<GalleryMesh> folder_meshes(const std::string& folder, int threads) {
    std::vector<fs::path> files;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(folder, error)) {
        const std::string ext = entry.path().extension().string();
        if (entry.is_regular_file() && (ext == ".obj" || ext == ".off" || ext == ".ply")) files.push_back(entry.path());
    }
    if (error) throw InputError("--meshes: cannot list " + quoted_text(folder) + ": " + error.message());
    std::sort(files.begin(), files.end());
    std::vector<GalleryMesh> out;
    for (const fs::path& file : files) {
        GalleryMesh m;
        m.slug = "mesh_" + file.stem().string();
        m.title = file.filename().string();
        m.file = file.string();
        m.mesh = load_mesh(file.string());
        if (orient_outward(m.mesh, threads)) {
            m.input = "--outward";
            m.note = "Its faces wind clockwise seen from outside (negative volume); --outward reverses them so that "
                     "normals point outwards and the signs of mean curvature and dihedral angle are right.";
        }
        out.push_back(std::move(m));
    }
    return out;
}

// The sample mesh that ships with baryviz: data/meshes/armadillo.obj of the source tree (a CLI run
// from its build tree), else of the installed data directory (<prefix>/share/baryviz/meshes, the
// prefix configured), else of ../share/baryviz next to the executable (an install moved, or made
// with `cmake --install --prefix P`; Linux only: found through /proc/self/exe). The path found is
// the one its render commands name. nullopt, and `searched` says where it looked, when none has it.
std::optional<fs::path> sample_mesh_file(std::string& searched) {
    std::vector<fs::path> folders;
#ifdef BARYVIZ_SOURCE_DATA_DIR
    folders.emplace_back(BARYVIZ_SOURCE_DATA_DIR);
#endif
#ifdef BARYVIZ_INSTALLED_DATA_DIR
    folders.emplace_back(BARYVIZ_INSTALLED_DATA_DIR);
#endif
    std::error_code exe_error;
    const fs::path exe = fs::read_symlink("/proc/self/exe", exe_error);
    if (!exe_error && exe.has_parent_path()) {
        const fs::path relative = (exe.parent_path().parent_path() / "share" / "baryviz").lexically_normal();
        if (std::find(folders.begin(), folders.end(), relative) == folders.end()) folders.push_back(relative);
    }
    for (const fs::path& folder : folders) {
        const fs::path file = folder / "meshes" / "armadillo.obj";
        std::error_code error;
        if (fs::is_regular_file(file, error)) return file;
        searched += (searched.empty() ? "" : " or ") + file.string();
    }
    if (searched.empty()) searched = "(no data folder compiled in)";
    return std::nullopt;
}

GalleryMesh sample_mesh(const fs::path& file) {
    GalleryMesh m;
    m.slug = "armadillo";
    m.file = file.string();
    m.mesh = load_mesh(m.file);
    m.title = "Armadillo (Stanford, decimated)";
    m.note = "A real scanned mesh, shipped with baryviz: the Stanford Armadillo decimated to " +
             std::to_string(m.mesh.triangle_count()) +
             " triangles by edge collapse (closed, genus 0) and turned to face the camera. Armadillo model courtesy "
             "of the Stanford Computer Graphics Laboratory, Stanford 3D Scanning Repository (source, terms and how it "
             "was made: data/meshes/README.md). Rendered at twice the size of the other rows, so that its vertex and "
             "edge regions are several pixels wide.";
    m.scale = 2;
    return m;
}

struct Rendered {
    std::string file;  // relative to DIR
    std::string caption;
    std::string command;
};

}  // namespace

int run_gallery(int argc, char** argv) {
    ArgParser p("gallery", "-o DIR [--meshes DIR] [options]",
                "Renders every mode on the built-in shapes (and on each mesh of --meshes) and writes DIR/index.html, "
                "a contact sheet with the thesis's comparisons.");
    p.option("-o", "DIR", "output folder (created if needed)");
    p.option("--meshes", "DIR", "also render every .obj/.off/.ply file of this folder (e.g. ../shared/meshes)");
    p.option("--size", "N", "image side in pixels", "320");
    p.option("--threads", "N", "worker threads, 0 = all cores (the images do not depend on it)", "0");
    p.option("--samples", "N",
             "samples per pixel of every mode's image (render --samples): 4 anti-aliases silhouettes and region "
             "borders; 1 draws them single-sample, as the reference images",
             "4");
    if (!p.parse(argc, argv)) return 0;
    const std::string out = p.get("-o");
    const int size = static_cast<int>(p.get_int("--size", 16, 4096));
    const int threads = static_cast<int>(p.get_int("--threads", 0, 1024));
    const int samples = static_cast<int>(p.get_int("--samples", 1, kMaxSamples));
    if (!is_supported_sample_count(samples)) throw InputError("--samples: expected 1, 2, 4, 8 or 16, got " + std::to_string(samples));

    std::error_code error;
    if (out.empty()) throw InputError("-o: empty folder name");
    if (fs::exists(out, error) && !fs::is_directory(out, error)) {
        throw InputError("-o: cannot create folder " + quoted_text(out) + ": a file of that name exists");
    }
    if (p.has("--meshes") && !fs::is_directory(p.get("--meshes"), error)) {
        throw InputError("--meshes: " + quoted_text(p.get("--meshes")) + " is not a folder");
    }
    std::vector<GalleryMesh> meshes = builtin_meshes(threads);
    std::string searched;
    const std::optional<fs::path> sample = sample_mesh_file(searched);
    const std::string no_sample = "no sample mesh at " + searched + ": the armadillo row is left out";
    if (sample) meshes.push_back(sample_mesh(*sample));
    if (p.has("--meshes")) {
        for (GalleryMesh& m : folder_meshes(p.get("--meshes"), threads)) meshes.push_back(std::move(m));
    }
    fs::create_directories(out, error);
    if (error) throw InputError("-o: cannot create " + quoted_text(out) + ": " + error.message());

    const std::vector<Shot> shots = gallery_shots();
    // Every file the gallery writes, checked before the first is: a directory or FIFO where an
    // image or index.html goes fails now, not after a hundred images.
    for (const GalleryMesh& gm : meshes) {
        const fs::path folder = fs::path(out) / gm.slug;
        if (fs::exists(folder, error) && !fs::is_directory(folder, error)) {
            throw InputError("-o: cannot create folder " + quoted_text(folder.string()) + ": a file of that name exists");
        }
        if (!fs::is_directory(folder, error)) continue;
        for (const Shot& shot : shots) check_output_file("-o", (folder / (shot.key + ".png")).string());
    }
    check_output_file("-o", (fs::path(out) / "index.html").string());
    // Said once the arguments are known good, so that an error stays one line.
    if (!sample) std::cerr << "baryviz: gallery: " << printable_message(no_sample) << "\n";
    // The averaging regions (thesis 3.3.1), one idea per row rather than one mode per image; it
    // checks its own files before it writes the first, and before any image of the rows below.
    std::ostringstream averaging_regions_html;
    write_averaging_regions_figure(fs::path(out), size, threads, averaging_regions_html);
    // The listings as printed beside their corrections (gallery_literal.hpp), likewise.
    std::ostringstream literal_html;
    write_thesis_literal_section(fs::path(out), size, threads, literal_html);
    std::size_t total = 0;
    for (const GalleryMesh& gm : meshes) {
        for (const Shot& shot : shots) total += !(shot.needs_uvs && gm.mesh.corner_uvs.empty());
    }
    std::size_t done = 0;
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::vector<Rendered>> rendered(meshes.size());

    for (std::size_t mi = 0; mi < meshes.size(); ++mi) {
        const GalleryMesh& gm = meshes[mi];
        const vis::MeshGeometry geometry = vis::build_mesh_geometry(gm.mesh, threads);
        fs::create_directories(fs::path(out) / gm.slug, error);
        if (error) throw InputError("-o: cannot create " + quoted_text((fs::path(out) / gm.slug).string()) + ": " + error.message());
        // The edge comparison shares the range of the raw edge values.
        const vis::ElementData dihedral = vis::builtin_data(geometry, "dihedral");
        vis::Scene range_scene;
        const vis::DataColoring edge_coloring = vis::data_coloring(range_scene, dihedral);

        const int side = size * gm.scale;
        // Lines every few pixels hide what they outline: no borders or wireframe on dense meshes.
        const bool dense = gm.mesh.triangle_count() * 60 > static_cast<std::size_t>(side) * side;
        for (const Shot& shot : shots) {
            if (shot.needs_uvs && gm.mesh.corner_uvs.empty()) continue;  // e.g. the armadillo: no vt
            const auto t0 = std::chrono::steady_clock::now();
            // The command printed under the image, then parsed by `render`'s own code into the
            // scene drawn: the caption is right by construction.
            std::vector<std::string> words{"render"};
            if (!gm.file.empty()) words.push_back(gm.file);
            for (std::string& w : split_words(gm.input + " --mode " + shot.mode + " " + shot.options)) {
                words.push_back(std::move(w));
            }
            if (dense) {
                std::erase_if(words, [](const std::string& w) { return w == "--borders" || w == "--wireframe"; });
                const auto style = std::find(words.begin(), words.end(), "--wireframe-style");
                if (style != words.end()) words.erase(style, std::min(style + 2, words.end()));
            }
            const vis::RenderMode& mode = vis::render_mode_by_name(shot.mode);
            if (option_value(words, "--data").value_or(std::string(mode.default_data)) == "dihedral") {
                words.push_back("--range=" + format_float(edge_coloring.range.lo) + ":" +
                                format_float(edge_coloring.range.hi));
                words.insert(words.end(), {"--colormap", std::string(edge_coloring.map->name())});
            }
            if (samples > 1) words.insert(words.end(), {"--samples", std::to_string(samples)});
            words.insert(words.end(), {"--background", "1,1,1", "--size", std::to_string(side) + "x" + std::to_string(side),
                                       "-o", shot.key + ".png"});
            const ArgParser parser = parse_render_command(words);
            vis::Scene scene = render_scene(parser, mode, gm.mesh, geometry);
            scene.state.threads = threads;  // changes nothing but the speed
            const std::string file = gm.slug + "/" + shot.key + ".png";
            write_png((fs::path(out) / file).string(), vis::render_image(scene, mode));
            std::string caption = shot.caption;
            const bool lines = shot.options.find("--borders") != std::string::npos ||
                               shot.options.find("--wireframe") != std::string::npos;
            if (dense && lines) caption += " (lines left out: the mesh is too dense at this size)";
            std::string command = "baryviz";
            for (const std::string& w : words) {
                command += ' ';
                command += shell_word(w);  // (not " " + ...: GCC 12 warns falsely, -Wrestrict)
            }
            rendered[mi].push_back({file, caption, command});
            ++done;
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            std::printf("[%3zu/%zu] %-28s %-28s %6.3f s\n", done, total, gm.title.c_str(), shot.key.c_str(), seconds);
            std::fflush(stdout);
        }
    }

    // The contact sheet.
    std::ostringstream html;
    html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<title>baryviz gallery</title>\n<style>\n"
            "body{font-family:sans-serif;margin:24px;background:#fafafa;color:#222;max-width:1400px}\n"
            "h1{font-size:22px}h2{font-size:18px;margin-top:36px}h3{font-size:15px;margin:18px 0 6px}\n"
            ".row{display:flex;flex-wrap:wrap;gap:12px}\n"
            "figure{margin:0;width:min-content}figure img{display:block;border:1px solid #ccc;image-rendering:pixelated}\n"
            "figcaption{font-size:12px;margin-top:4px;min-width:" << size << "px}\n"
            "figcaption.literal{font-style:italic}\n"
            "code{font-size:10px;color:#666;word-break:break-all}\np{max-width:1000px}\n"
            "</style>\n</head>\n<body>\n<h1>baryviz gallery</h1>\n"
            "<p>Every visualization mode of <i>Barycentric Data Visualization for Triangle Meshes</i> (C. Volpini, "
            "2018), rendered by the bit-reproducible CPU reference rasterizer. Each image is what the command under it "
            "makes. Sections in parentheses are the thesis's.</p>\n";
    if (!sample) html << "<p>" << html_escape(no_sample) << ".</p>\n";
    auto figure = [&](const Rendered& r) {
        html << "<figure><img src=\"" << html_escape(r.file) << "\" alt=\"" << html_escape(r.caption)
             << "\"><figcaption>" << html_escape(r.caption) << "<br><code>" << html_escape(r.command)
             << "</code></figcaption></figure>\n";
    };
    auto find = [&](std::size_t mesh, const std::string& key) -> const Rendered& {
        for (const Rendered& r : rendered[mesh]) {
            if (r.file == meshes[mesh].slug + "/" + key + ".png") return r;
        }
        throw std::logic_error("gallery: no shot " + key);
    };
    for (const Comparison& c : comparisons()) {
        html << "<h2>" << html_escape(c.title) << "</h2>\n<p>" << html_escape(c.text) << "</p>\n";
        for (std::size_t mi = 0; mi < meshes.size(); ++mi) {
            html << "<h3>" << html_escape(meshes[mi].title) << "</h3>\n<div class=\"row\">\n";
            for (const std::string& key : c.keys) figure(find(mi, key));
            html << "</div>\n";
        }
    }
    html << averaging_regions_html.str();
    html << literal_html.str();
    html << "<h2>Every mode</h2>\n";
    for (std::size_t mi = 0; mi < meshes.size(); ++mi) {
        html << "<h3>" << html_escape(meshes[mi].title) << " (" << meshes[mi].mesh.triangle_count()
             << " triangles)</h3>\n";
        if (!meshes[mi].note.empty()) html << "<p>" << html_escape(meshes[mi].note) << "</p>\n";
        html << "<div class=\"row\">\n";
        for (const Rendered& r : rendered[mi]) figure(r);
        html << "</div>\n";
    }
    html << "</body>\n</html>\n";
    const std::string index = (fs::path(out) / "index.html").string();
    write_file_atomically(index, html.str());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("wrote %zu images and %s in %.1f s\n", done, index.c_str(), seconds);
    return 0;
}

}  // namespace baryviz::cli
