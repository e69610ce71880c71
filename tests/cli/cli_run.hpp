#pragma once
// Helpers for end-to-end tests of the `baryviz` executable: a scratch directory that cleans up
// after itself, and running a command line with its exit status and output.
#include <doctest/doctest.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace baryviz::test {

class ScratchDir {
public:
    explicit ScratchDir(const std::string& tag = "cli") {
        static std::atomic<int> counter{0};
        path_ = std::filesystem::temp_directory_path() /
                ("baryviz-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

struct Run {
    int status = -1;
    std::string output;  // stdout and stderr together
};

// Runs a shell command line, stdout and stderr together.
inline Run run_shell(const std::string& command) {
    Run run;
    FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
    REQUIRE(pipe != nullptr);
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.output.append(buffer, n);
    const int raw = ::pclose(pipe);
    run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return run;
}

// Runs `baryviz <arguments>` through the shell.
inline Run run_baryviz(const std::string& arguments) {
    return run_shell(std::string("'") + BARYVIZ_CLI_PATH + "' " + arguments);
}

inline std::string quote(const std::string& path) { return "'" + path + "'"; }
inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Counts the lines of `text` (a one-line error has exactly one).
inline int line_count(const std::string& text) {
    int n = 0;
    for (char c : text) n += c == '\n';
    return n + (!text.empty() && text.back() != '\n' ? 1 : 0);
}

}  // namespace baryviz::test
