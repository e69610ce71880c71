// `baryviz view`: an interactive OpenGL window on a mesh -- orbit, pan, zoom, cycle modes, data,
// colour maps and overlays, save screenshots, and compare the view with the CPU reference.
//
// The window shows the OpenGL backend's own offscreen render, blitted 1:1 (gl/window.hpp), so a
// screenshot is exactly what the backend drew. `--screenshot OUT.png --frames N` renders N frames
// (after the keys of --keys, one a frame) and saves the last one: the scriptable form.
#include "args.hpp"
#include "commands.hpp"
#include "gl_backend.hpp"
#include "mesh_input.hpp"
#include "scene_options.hpp"
#include "view_data.hpp"

#include "baryviz/util/error.hpp"

#ifdef BARYVIZ_HAVE_OPENGL
#include "baryviz/gl/offscreen_target.hpp"
#include "baryviz/gl/orbit_camera.hpp"
#include "baryviz/gl/renderer.hpp"
#include "baryviz/gl/tolerance.hpp"
#include "baryviz/gl/window.hpp"
#include "baryviz/image/png.hpp"
#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/vis/builtin_data.hpp"
#include "baryviz/vis/mesh_geometry.hpp"
#include "baryviz/vis/overlay_passes.hpp"

#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <utility>
#include <vector>
#endif

namespace baryviz::cli {

#ifdef BARYVIZ_HAVE_OPENGL

namespace {

constexpr const char* kKeys =
    "mouse: left drag orbits, right (or Shift+left) drag pans, wheel zooms\n"
    "  M / Shift+M  next / previous mode          D  next data quantity of the mode\n"
    "  C            next colour map               W  wireframe on/off\n"
    "  B            region borders on/off         A  anti-aliased region borders on/off\n"
    "  I            isolines (0, 5, 10)           L  lighting of data colours on/off\n"
    "  R            reference: the CPU image of this view vs the GL one (error mask; again: the CPU image;\n"
    "               again: back to OpenGL)\n"
    "  S            save a screenshot (the --screenshot name, or baryviz-view-N.png)\n"
    "  Home / 0     reset the camera              H  this help          Q / Esc  quit";

// The reference's image of `scene` seen by `camera` (vis::render with a camera of our own: the same
// passes).
ImageRGBA8 reference_image(const vis::Scene& scene, const vis::RenderMode& mode, const vis::Camera& camera) {
    vis::validate_scene(scene, mode);
    vis::Scene s = scene;
    s.state.viewport = {0, 0, s.width, s.height};
    Framebuffer fb(s.width, s.height);  // single-sample, as the window's default framebuffer
    fb.clear(s.background, 1.0f);
    vis::draw_scene_passes(s, mode, camera, fb);  // the mode, and the --wireframe-style lines / --points / --blend passes
    return fb.read_rgba8();
}

enum class Display { live, difference, reference };

class Viewer {
public:
    Viewer(const ArgParser& args, const Mesh& mesh, const vis::MeshGeometry& geometry, gl::Window& window,
           gl::SourceOverrides overrides)
        : args_(args), mesh_(mesh), geometry_(geometry), window_(window), renderer_(std::move(overrides)) {
        const std::string first = args.get("--mode");
        for (std::size_t i = 0; i < vis::render_modes().size(); ++i) {
            if (vis::render_modes()[i].name == first) mode_ = i;
        }
        vis::render_mode_by_name(first);  // an unknown name is an InputError
        colormaps_.push_back("auto");
        for (std::string_view n : vis::colormap_names()) colormaps_.emplace_back(n);
        base_.mesh = &mesh_;
        base_.geometry = &geometry_;
        apply_view_options(args, kMaxFramebufferSide, base_);
        scene_from_options();
    }

    const vis::RenderMode& mode() const { return vis::render_modes()[mode_]; }

    // Renders the current view into the back buffer (and keeps the GL image for the reference key).
    void draw() {
        scene_.width = window_.framebuffer_width();
        scene_.height = window_.framebuffer_height();
        if (scene_.width < 1 || scene_.height < 1) return;  // minimised
        const vis::Camera camera = this->camera();
        if (!target_ || target_->width() != scene_.width || target_->height() != scene_.height) {
            target_ = std::make_unique<gl::OffscreenTarget>(scene_.width, scene_.height);
        }
        if (display_ == Display::live) {
            target_->bind();
            renderer_.draw(scene_, mode(), camera);
            window_.show(*target_);
        } else {
            window_.show(display_ == Display::difference ? difference_ : reference_);
        }
        window_.set_title(title());
    }

    // Applies one event; returns false to quit.
    bool handle(const gl::InputEvent& e) {
        using gl::InputEvent;
        if (e.kind == InputEvent::Kind::drag) {
            if (e.button == 1 || e.shift) {
                orbit_.pan(e.dx, e.dy, scene_.height);
            } else if (e.button == 0) {
                orbit_.orbit(e.dx, e.dy);
            }
            display_ = Display::live;
            return true;
        }
        if (e.kind == InputEvent::Kind::scroll) {
            orbit_.zoom(e.dy);
            display_ = Display::live;
            return true;
        }
        if (e.kind == InputEvent::Kind::resize) {
            display_ = Display::live;
            return true;
        }
        if (e.key == gl::Key::escape) return false;
        if (e.key == gl::Key::home) orbit_.reset();
        if (e.key != gl::Key::character) return true;
        return key(e.character, e.shift);
    }

    bool key(char c, bool shift) {
        const std::size_t n = vis::render_modes().size();
        switch (c) {
            case 'Q': return false;
            case 'M': mode_ = (mode_ + (shift ? n - 1 : 1)) % n; data_ = 0; scene_from_options(); break;
            case 'D': ++data_; scene_from_options(); break;
            case 'C': colormap_ = (colormap_ + 1) % colormaps_.size(); scene_from_options(); break;
            case 'W': scene_.wireframe = !scene_.wireframe; break;
            case 'B': if (mode().regions) scene_.borders = !scene_.borders; break;
            case 'A': scene_.antialias = !scene_.antialias; break;
            case 'L': scene_.lit = !scene_.lit; break;
            case 'I':
                if (mode().interpolated && scene_.data) scene_.isolines = scene_.isolines == 0 ? 5 : scene_.isolines == 5 ? 10 : 0;
                break;
            case '0': orbit_.reset(); break;
            case 'H': std::cout << kKeys << "\n"; break;
            case 'S': screenshot_requested_ = true; return true;  // after the next draw
            case 'R': reference(); return true;
            default: return true;
        }
        display_ = Display::live;
        return true;
    }

    // The S key was pressed since the last call.
    bool screenshot_requested() { return std::exchange(screenshot_requested_, false); }

    // Saves what the back buffer holds now (call after draw(), before swap()).
    void screenshot(const std::string& path) {
        std::string out = path;
        if (out.empty()) out = args_.has("--screenshot") ? args_.get("--screenshot") : "baryviz-view-" + std::to_string(++shots_) + ".png";
        write_png(out, window_.read_back());
        std::cout << "screenshot: " << out << " (" << window_.framebuffer_width() << "x" << window_.framebuffer_height()
                  << ", " << mode().name << ")\n";
    }

private:
    vis::Camera camera() const {
        return scene_.camera_mode == vis::CameraMode::window ? vis::window_camera(scene_.width, scene_.height)
                                                             : orbit_.camera(mesh_, scene_.width, scene_.height);
    }

    // The data, colour map and overlays: the command line's, then the keys' choices on top.
    void scene_from_options() {
        const bool wireframe = scene_.wireframe, borders = scene_.borders, antialias = scene_.antialias, lit = scene_.lit;
        const int isolines = scene_.isolines;
        const bool first = !initialised_;
        scene_ = base_;
        apply_scene_options(args_, mode(), geometry_, scene_);
        if (mode().data == vis::DataUse::none) scene_.data.reset();
        if (!first && !view_quantities(mode()).empty()) {
            // The quantity the keys chose, with the command line's --boundary and --area as
            // apply_scene_options (which checked both) gives them to the first one (view_data.hpp).
            scene_.data = view_quantity_data(geometry_, mode(), data_, view_data_options(args_.get("--boundary"), scene_.area));
        }
        if (!first) {
            scene_.wireframe = wireframe;
            scene_.borders = borders && mode().regions;
            scene_.antialias = antialias;
            scene_.lit = lit;
            scene_.isolines = mode().interpolated && scene_.data ? isolines : 0;
            if (colormap_ > 0) scene_.colormap = colormaps_[colormap_];
        }
        if (!mode().interpolated) scene_.isolines = 0;
        if (!mode().regions) scene_.borders = false;
        if (scene_.interpolation == vis::InterpolationRoute::color && !(mode().name == "interpolate" || mode().name == "curvature-gouraud")) {
            scene_.interpolation = vis::InterpolationRoute::value;
        }
        initialised_ = true;
    }

    // The R key: live -> difference -> reference -> live.
    void reference() {
        if (display_ == Display::difference) {
            display_ = Display::reference;
            return;
        }
        if (display_ == Display::reference) {
            display_ = Display::live;
            return;
        }
        if (!target_) return;  // nothing drawn yet
        const ImageRGBA8 gl_image = target_->read_rgba8();
        reference_ = reference_image(scene_, mode(), camera());
        const gl::Tolerance tolerance = gl::default_tolerance(mode().name);
        const gl::Verdict v = gl::judge(reference_, gl_image, tolerance);
        difference_ = v.comparison.error_mask();
        display_ = Display::difference;
        const CompareResult& c = v.comparison;
        std::cout << "reference (" << mode().name << "): " << c.differing_pixels << " pixels differ, max "
                  << std::max({c.max_abs_difference[0], c.max_abs_difference[1], c.max_abs_difference[2]})
                  << ", unexplained (T " << tolerance.threshold << ", P " << tolerance.position_tolerance
                  << ") " << c.unexplained_pixels << " of " << v.allowed << " allowed: "
                  << (v.within() ? "within tolerance" : "OUTSIDE tolerance") << "\n";
    }

    std::string title() const {
        std::string t = "baryviz view: " + mesh_.source + " | " + std::string(mode().name);
        if (scene_.data) t += " | " + scene_.data->name;
        if (mode().data != vis::DataUse::none) t += " | " + (scene_.colormap.empty() ? std::string("auto") : scene_.colormap);
        if (display_ == Display::difference) t += " | reference: error mask (R: CPU image)";
        if (display_ == Display::reference) t += " | reference: CPU image (R: back)";
        return t + " | " + window_.info().renderer;
    }

    const ArgParser& args_;
    const Mesh& mesh_;
    const vis::MeshGeometry& geometry_;
    gl::Window& window_;
    gl::Renderer renderer_;
    std::unique_ptr<gl::OffscreenTarget> target_;
    gl::OrbitCamera orbit_;
    vis::Scene base_, scene_;
    std::size_t mode_ = 0, data_ = 0, colormap_ = 0;
    std::vector<std::string> colormaps_;
    bool initialised_ = false;
    Display display_ = Display::live;
    ImageRGBA8 difference_, reference_;
    int shots_ = 0;
    bool screenshot_requested_ = false;
};

}  // namespace

int run_view(int argc, char** argv) {
    ArgParser p("view", "MESH|--shape S [options] [--screenshot OUT.png --frames N]",
                std::string("Opens an OpenGL window on a mesh: the OpenGL backend's rendering of the same scenes as\n"
                            "'baryviz render', interactively.\n") + kKeys);
    add_mesh_input_options(p);
    p.option("--mode", "MODE", "the first mode shown (see 'baryviz render --help')", "phong");
    add_view_options(p, "800x800");
    add_scene_options(p);
    p.option("--screenshot", "OUT.png", "with --frames: render, save the last frame there and exit");
    p.option("--frames", "N", "frames to render before the screenshot, 1..1000", "1");
    p.option("--keys", "KEYS", "key presses applied first, one a frame, letters as the keys above without Shift (e.g. 'mmw': two "
                       "modes on, wireframe on)");
    p.option("--glsl-dir", "DIR", "use the *.glsl files of DIR instead of the embedded ones of the same name");
    if (!p.parse(argc, argv)) return 0;

    const int frames = static_cast<int>(p.get_int("--frames", 1, 1000));
    const bool scripted = p.has("--screenshot");
    if (scripted) {  // checked before the window opens and before any 'S' screenshot is written
        std::vector<NamedInput> inputs = mesh_input_files(p);
        for (NamedInput& input : scene_input_files(p)) inputs.push_back(std::move(input));
        check_output_file("--screenshot", p.get("--screenshot"));
        refuse_output_onto_inputs("--screenshot", p.get("--screenshot"), inputs);
    }
    const std::string keys = p.has("--keys") ? p.get("--keys") : "";
    gl::SourceOverrides overrides;
    if (p.has("--glsl-dir")) overrides = gl::read_source_overrides(p.get("--glsl-dir"));
    vis::Scene sized;
    apply_view_options(p, kMaxFramebufferSide, sized);
    const Mesh mesh = posed_mesh_from_arguments(p);
    const vis::MeshGeometry geometry = vis::build_mesh_geometry(mesh);

    gl::Window window("baryviz view", sized.width, sized.height);
    Viewer viewer(p, mesh, geometry, window, std::move(overrides));
    std::cout << "renderer: " << window.info().renderer << " | OpenGL " << window.info().version << " | "
              << window.info().platform << "\n";
    if (!scripted) std::cout << kKeys << "\n";

    bool dirty = true;
    for (int frame = 1; !window.should_close(); ++frame) {
        bool running = true;
        for (const gl::InputEvent& e : window.events(!scripted && !dirty)) {
            running = running && viewer.handle(e);
            dirty = true;
        }
        if (frame <= static_cast<int>(keys.size())) {
            const char c = keys[static_cast<std::size_t>(frame - 1)];
            running = running && viewer.key(static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c), false);
            dirty = true;
        }
        if (!running) break;
        const bool shoot = viewer.screenshot_requested();
        if (dirty || scripted || shoot) viewer.draw();
        if (shoot) viewer.screenshot("");
        dirty = false;
        if (scripted && frame >= std::max(frames, static_cast<int>(keys.size()) + 1)) {
            viewer.screenshot(p.get("--screenshot"));
            break;
        }
        window.swap();
    }
    return 0;
}

#else

int run_view(int, char**) { throw InputError(without_opengl_message("view")); }

#endif

}  // namespace baryviz::cli
