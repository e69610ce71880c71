// GLFW windows (window.hpp): context creation, input events, blitting images in, reading back.
#include "baryviz/gl/window.hpp"

#include <epoxy/gl.h>

#include <GLFW/glfw3.h>

#include <cstring>
#include <string>

namespace baryviz::gl {

namespace {

std::string& last_glfw_error() {
    static std::string message;
    return message;
}

void on_glfw_error(int, const char* description) { last_glfw_error() = description ? description : "unknown error"; }

InputEvent key_event(int key, int mods) {
    InputEvent e;
    e.kind = InputEvent::Kind::key;
    e.shift = (mods & GLFW_MOD_SHIFT) != 0;
    e.control = (mods & GLFW_MOD_CONTROL) != 0;
    if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) {
        e.key = Key::character;
        e.character = static_cast<char>('A' + (key - GLFW_KEY_A));
    } else if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) {
        e.key = Key::character;
        e.character = static_cast<char>('0' + (key - GLFW_KEY_0));
    } else {
        switch (key) {
            case GLFW_KEY_EQUAL: e.key = Key::character; e.character = '='; break;
            case GLFW_KEY_MINUS: e.key = Key::character; e.character = '-'; break;
            case GLFW_KEY_COMMA: e.key = Key::character; e.character = ','; break;
            case GLFW_KEY_PERIOD: e.key = Key::character; e.character = '.'; break;
            case GLFW_KEY_ESCAPE: e.key = Key::escape; break;
            case GLFW_KEY_SPACE: e.key = Key::space; break;
            case GLFW_KEY_TAB: e.key = Key::tab; break;
            case GLFW_KEY_HOME: e.key = Key::home; break;
            case GLFW_KEY_LEFT: e.key = Key::left; break;
            case GLFW_KEY_RIGHT: e.key = Key::right; break;
            case GLFW_KEY_UP: e.key = Key::up; break;
            case GLFW_KEY_DOWN: e.key = Key::down; break;
            default: e.key = Key::none; break;
        }
    }
    return e;
}

}  // namespace

struct Window::Glfw {
    GLFWwindow* window = nullptr;
    std::vector<InputEvent> pending;
    double cursor_x = 0, cursor_y = 0;
    bool cursor_known = false;
    GLuint image_texture = 0, image_framebuffer = 0;

    static Glfw& of(GLFWwindow* w) { return *static_cast<Glfw*>(glfwGetWindowUserPointer(w)); }

    void install_callbacks() {
        glfwSetWindowUserPointer(window, this);
        glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int mods) {
            if (action == GLFW_RELEASE) return;
            const InputEvent e = key_event(key, mods);
            if (e.key != Key::none) of(w).pending.push_back(e);
        });
        glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
            Glfw& g = of(w);
            const double dx = g.cursor_known ? x - g.cursor_x : 0.0, dy = g.cursor_known ? y - g.cursor_y : 0.0;
            g.cursor_x = x;
            g.cursor_y = y;
            g.cursor_known = true;
            const int buttons[3] = {GLFW_MOUSE_BUTTON_LEFT, GLFW_MOUSE_BUTTON_RIGHT, GLFW_MOUSE_BUTTON_MIDDLE};
            for (int b = 0; b < 3; ++b) {
                if (glfwGetMouseButton(w, buttons[b]) != GLFW_PRESS || (dx == 0.0 && dy == 0.0)) continue;
                InputEvent e;
                e.kind = InputEvent::Kind::drag;
                e.button = b;
                e.dx = dx;
                e.dy = dy;
                e.shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
                e.control = glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
                            glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
                g.pending.push_back(e);
                break;
            }
        });
        glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
            InputEvent e;
            e.kind = InputEvent::Kind::scroll;
            e.dy = dy;
            of(w).pending.push_back(e);
        });
        glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) {
            InputEvent e;
            e.kind = InputEvent::Kind::resize;
            of(w).pending.push_back(e);
        });
        glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) {  // exposed: draw again
            InputEvent e;
            e.kind = InputEvent::Kind::resize;
            of(w).pending.push_back(e);
        });
    }

    // Blits the colour of `read_framebuffer` (width × height) into the back buffer.
    void blit(GLuint read_framebuffer, int width, int height) {
        int w = 0, h = 0;
        glfwGetFramebufferSize(window, &w, &h);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        glDrawBuffer(GL_BACK);
        glViewport(0, 0, w, h);
        glDisable(GL_SCISSOR_TEST);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, read_framebuffer);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
};

Window::Window(const std::string& title, int width, int height) : glfw_(std::make_unique<Glfw>()) {
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit()) throw ContextError("no window: GLFW cannot start (" + last_glfw_error() + ")");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 0);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
    glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_FALSE);
    glfw_->window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (glfw_->window == nullptr) {
        const std::string why = last_glfw_error();
        glfwTerminate();
        throw ContextError("no window with an OpenGL 3.3 core context: " + why);
    }
    glfwMakeContextCurrent(glfw_->window);
    glfwSwapInterval(1);
    glfw_->install_callbacks();
    glGenTextures(1, &glfw_->image_texture);
    glGenFramebuffers(1, &glfw_->image_framebuffer);
    info_ = query_gl_info();
    info_.platform = std::string("GLFW ") + glfwGetVersionString();
}

Window::~Window() {
    glDeleteFramebuffers(1, &glfw_->image_framebuffer);
    glDeleteTextures(1, &glfw_->image_texture);
    glfwDestroyWindow(glfw_->window);
    glfwTerminate();
}

bool Window::should_close() const { return glfwWindowShouldClose(glfw_->window) != 0; }

std::vector<InputEvent> Window::events(bool wait) {
    if (wait && glfw_->pending.empty()) {
        glfwWaitEvents();
    } else {
        glfwPollEvents();
    }
    std::vector<InputEvent> out;
    out.swap(glfw_->pending);
    return out;
}

int Window::framebuffer_width() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(glfw_->window, &w, &h);
    return w;
}

int Window::framebuffer_height() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(glfw_->window, &w, &h);
    return h;
}

void Window::set_title(const std::string& title) { glfwSetWindowTitle(glfw_->window, title.c_str()); }

void Window::show(const OffscreenTarget& target) { glfw_->blit(target.framebuffer(), target.width(), target.height()); }

void Window::show(const ImageRGBA8& image) {
    ImageRGBA8 bottom_up(image.width, image.height);
    const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 4;
    for (int row = 0; row < image.height; ++row) std::memcpy(bottom_up.at(0, row), image.at(0, image.height - 1 - row), row_bytes);
    glBindTexture(GL_TEXTURE_2D, glfw_->image_texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 bottom_up.pixels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, glfw_->image_framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, glfw_->image_texture, 0);
    glfw_->blit(glfw_->image_framebuffer, image.width, image.height);
}

ImageRGBA8 Window::read_back() const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    return read_bound_framebuffer(framebuffer_width(), framebuffer_height());
}

void Window::swap() { glfwSwapBuffers(glfw_->window); }

}  // namespace baryviz::gl
