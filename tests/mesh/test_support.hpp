#pragma once
// Helpers shared by the mesh and geometry tests: a scratch directory for files the tests write,
// and the message of the InputError an expression throws.
#include "baryviz/util/error.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace test_support {

class ScratchDir {
public:
    explicit ScratchDir(const std::string& tag) {
        path_ = std::filesystem::temp_directory_path() /
                ("baryviz-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    // Writes bytes to a file in the directory and returns its path.
    std::string write(const std::string& name, const std::string& bytes) const {
        const auto p = (path_ / name).string();
        std::ofstream out(p, std::ios::binary);
        out << bytes;
        return p;
    }
    std::string path(const std::string& name) const { return (path_ / name).string(); }

private:
    static int& counter() {
        static int n = 0;
        return n;
    }
    std::filesystem::path path_;
};

// The message of the baryviz::InputError that f() throws, or "<no InputError>".
template <class F>
std::string input_error(F&& f) {
    try {
        f();
    } catch (const baryviz::InputError& e) {
        return e.what();
    }
    return "<no InputError>";
}

}  // namespace test_support
