#pragma once
// A window with an OpenGL 3.3 core context (GLFW; under X11 through GLX), for `baryviz view`:
// its input as plain events, showing an offscreen image 1:1, and reading back what it shows.
//
// Images reach the window by glBlitFramebuffer from an OffscreenTarget (or a texture, for a CPU
// image), pixel for pixel, so what the window shows -- and read_back() returns -- is what the
// renderer drew. Functions must be called on the thread that made the window.
#include "baryviz/gl/context.hpp"
#include "baryviz/gl/offscreen_target.hpp"
#include "baryviz/image/image.hpp"

#include <memory>
#include <string>
#include <vector>

namespace baryviz::gl {

// The keys the viewer understands, independent of GLFW.
enum class Key { none, character, escape, space, tab, home, left, right, up, down };

struct InputEvent {
    enum class Kind { key, drag, scroll, resize };
    Kind kind = Kind::key;
    Key key = Key::none;
    char character = 0;     // Key::character: 'A'..'Z', '0'..'9', '=', '-', ',', '.' (letters upper case)
    bool shift = false;     // key, drag: Shift held
    bool control = false;   // key, drag: Control held
    int button = 0;         // drag: 0 left, 1 right, 2 middle
    double dx = 0, dy = 0;  // drag: pixels moved (y downwards); scroll: wheel steps (dy > 0 away)
};
// Kind::resize also stands for "exposed": the window's contents must be drawn again.

class Window {
public:
    // Throws ContextError when GLFW cannot start (e.g. no X display) or gives no 3.3 core context.
    Window(const std::string& title, int width, int height);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    bool should_close() const;
    // The events since the last call; with `wait`, blocks until there is one.
    std::vector<InputEvent> events(bool wait);
    int framebuffer_width() const;
    int framebuffer_height() const;
    void set_title(const std::string& title);
    const GlInfo& info() const { return info_; }

    // Copies the target's colour into the back buffer, 1:1 at the lower-left corner (the rest
    // cleared to black).
    void show(const OffscreenTarget& target);
    // Shows an image in PNG layout (row 0 at the top) the same way.
    void show(const ImageRGBA8& image);
    // The back buffer now, in PNG layout: the frame about to be shown.
    ImageRGBA8 read_back() const;
    void swap();

private:
    struct Glfw;
    std::unique_ptr<Glfw> glfw_;
    GlInfo info_;
};

}  // namespace baryviz::gl
