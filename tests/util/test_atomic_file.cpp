// write_file_atomically under hostile conditions: non-regular targets, many threads on one path,
// a signal in the middle of a write; and printable(), the escaping of bytes in messages.
#include "baryviz/util/atomic_file.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/util/message.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <ostream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace {

class Scratch {
public:
    Scratch() {
        static std::atomic<int> counter{0};
        path_ = fs::temp_directory_path() / ("baryviz-util-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~Scratch() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(path_)) names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }
    std::size_t temporaries() const {
        std::size_t n = 0;
        for (const std::string& name : entries()) n += name.find(".tmp.") != std::string::npos;
        return n;
    }

private:
    fs::path path_;
};

std::string read_all(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const baryviz::InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

}  // namespace

TEST_CASE("atomic_file: a FIFO, a directory or a device is never replaced") {
    Scratch dir;
    REQUIRE(::mkfifo(dir.file("fifo").c_str(), 0600) == 0);
    fs::create_directory(dir.file("folder"));
    CHECK(error_of([&] { baryviz::write_file_atomically(dir.file("fifo"), "x"); }).find("is a FIFO") != std::string::npos);
    CHECK(error_of([&] { baryviz::write_file_atomically(dir.file("folder"), "x"); }).find("is a directory") != std::string::npos);
    struct stat st {};
    REQUIRE(::stat(dir.file("fifo").c_str(), &st) == 0);
    CHECK(S_ISFIFO(st.st_mode));
    CHECK(fs::is_directory(dir.file("folder")));
    // A symlink to a device counts as the device (as root, /dev/null must stay a device).
    fs::create_symlink("/dev/null", dir.file("null-link"));
    CHECK(error_of([&] { baryviz::write_file_atomically(dir.file("null-link"), "x"); }).find("is a device") != std::string::npos);
    CHECK(error_of([&] { baryviz::write_file_atomically("/dev/null", "x"); }).find("is a device") != std::string::npos);
    REQUIRE(::stat("/dev/null", &st) == 0);
    CHECK(S_ISCHR(st.st_mode));
    CHECK(dir.temporaries() == 0);
    CHECK_THROWS_AS(baryviz::check_output_file("-o", dir.file("fifo")), baryviz::InputError);
    CHECK_THROWS_AS(baryviz::check_output_file("-o", dir.file("no/such/x.png")), baryviz::InputError);
    CHECK_NOTHROW(baryviz::check_output_file("-o", dir.file("new.png")));
    CHECK_THROWS_AS(baryviz::check_input_file("MESH", dir.file("fifo")), baryviz::InputError);
    CHECK_THROWS_AS(baryviz::check_input_file("MESH", dir.file("folder")), baryviz::InputError);
}

TEST_CASE("atomic_file: an output that is an input, by identity, is refused") {
    Scratch dir;
    baryviz::write_file_atomically(dir.file("in.obj"), "v 0 0 0\n");
    fs::create_symlink(dir.file("in.obj"), dir.file("link.obj"));
    fs::create_hard_link(dir.file("in.obj"), dir.file("hard.obj"));
    const std::vector<baryviz::NamedInput> inputs = {{"MESH", dir.file("in.obj")}, {"--x", dir.file("missing")}};
    for (const std::string& out : {dir.file("in.obj"), dir.file("link.obj"), dir.file("hard.obj"), dir.file("./in.obj")}) {
        CAPTURE(out);
        CHECK(error_of([&] { baryviz::refuse_output_onto_inputs("-o", out, inputs); }).find("it is the input MESH") !=
              std::string::npos);
    }
    CHECK_NOTHROW(baryviz::refuse_output_onto_inputs("-o", dir.file("new.png"), inputs));
    CHECK(read_all(dir.file("in.obj")) == "v 0 0 0\n");
}

TEST_CASE("atomic_file: threads writing the same path never share a temporary file") {
    Scratch dir;
    const std::string path = dir.file("same.txt");
    std::atomic<int> failures{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 8; ++t) {
        threads.emplace_back([&, t] {
            const std::string content(100000, static_cast<char>('a' + t));
            for (int i = 0; i < 20; ++i) {
                try {
                    baryviz::write_file_atomically(path, [&](std::ostream& out) {
                        // In pieces, so that writes of different threads interleave.
                        for (std::size_t k = 0; k < content.size(); k += 997) out.write(content.data() + k, std::min<std::size_t>(997, content.size() - k));
                    });
                } catch (...) {
                    ++failures;
                }
            }
        });
    }
    for (auto& t : threads) t.join();
    CHECK(failures == 0);
    const std::string final_content = read_all(path);
    REQUIRE(final_content.size() == 100000);
    CHECK(final_content == std::string(100000, final_content[0]));  // one writer's whole file, never a mixture
    CHECK(dir.entries() == std::vector<std::string>{"same.txt"});
}

TEST_CASE("atomic_file: a producer that throws leaves nothing, an existing file is untouched") {
    Scratch dir;
    baryviz::write_file_atomically(dir.file("keep.txt"), "old");
    CHECK_THROWS_AS(baryviz::write_file_atomically(dir.file("keep.txt"),
                                                   [](std::ostream& out) {
                                                       out << "partial";
                                                       throw baryviz::InputError("stop");
                                                   }),
                    baryviz::InputError);
    CHECK(read_all(dir.file("keep.txt")) == "old");
    CHECK(dir.entries() == std::vector<std::string>{"keep.txt"});
}

namespace {

// In a child process: starts a slow write of `path`, reports on `ready` once the temporary file
// holds data, and keeps writing until it is killed (or 20 s pass).
[[noreturn]] void slow_writer(const std::string& path, int ready) {
    try {
        baryviz::write_file_atomically(path, [&](std::ostream& out) {
            const std::string chunk(1 << 16, 'x');
            const auto start = std::chrono::steady_clock::now();
            bool told = false;
            while (std::chrono::steady_clock::now() - start < std::chrono::seconds(20)) {
                out.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
                out.flush();
                if (!told) {
                    const char c = 'r';
                    (void)!::write(ready, &c, 1);
                    told = true;
                }
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            }
        });
    } catch (...) {
    }
    ::_exit(0);
}

}  // namespace

TEST_CASE("atomic_file helper: slow writer") {
    const char* path = std::getenv("BARYVIZ_ATOMIC_FILE_SLOW_WRITER");
    if (path == nullptr) return;
    const int sig = std::atoi(std::getenv("BARYVIZ_ATOMIC_FILE_SIGNAL"));
    std::signal(sig, SIG_DFL);
    slow_writer(path, std::atoi(std::getenv("BARYVIZ_ATOMIC_FILE_READY_FD")));
}

TEST_CASE("atomic_file: SIGTERM or SIGINT during a write leaves no temporary file, and the process dies of it") {
    for (const int sig : {SIGTERM, SIGINT}) {
        CAPTURE(sig);
        Scratch dir;
        int fds[2];
        REQUIRE(::pipe(fds) == 0);
        const pid_t child = ::fork();
        REQUIRE(child >= 0);
        if (child == 0) {
            ::close(fds[0]);
            // A fresh process (the test binary itself, the helper case alone): doctest has its
            // own SIGTERM/SIGINT handlers, which ours respects, and ours are installed once per
            // process -- the helper resets the signal to SIG_DFL before its first write.
            ::setenv("BARYVIZ_ATOMIC_FILE_SLOW_WRITER", dir.file("big.bin").c_str(), 1);
            ::setenv("BARYVIZ_ATOMIC_FILE_READY_FD", std::to_string(fds[1]).c_str(), 1);
            ::setenv("BARYVIZ_ATOMIC_FILE_SIGNAL", std::to_string(sig).c_str(), 1);
            const char* argv[] = {"baryviz_tests_util", "--test-case=atomic_file helper: slow writer", "--minimal", nullptr};
            ::execv("/proc/self/exe", const_cast<char* const*>(argv));
            ::_exit(127);
        }
        ::close(fds[1]);
        char c = 0;
        const bool ready = ::read(fds[0], &c, 1) == 1;
        ::close(fds[0]);
        if (!ready) {
            ::kill(child, SIGKILL);
            ::waitpid(child, nullptr, 0);
            FAIL("the child never started writing");
        }
        CHECK(dir.temporaries() == 1);  // the write is in progress: the test means something
        ::kill(child, sig);
        int status = 0;
        REQUIRE(::waitpid(child, &status, 0) == child);
        CHECK(WIFSIGNALED(status));
        if (WIFSIGNALED(status)) CHECK(WTERMSIG(status) == sig);
        CHECK(dir.entries().empty());  // neither the temporary file nor a half-written big.bin
    }
}

// Run in a fresh process (the test binary itself, this case alone), since the handlers are
// installed once per process and an earlier case of this process has done so.
TEST_CASE("atomic_file helper: host handlers") {
    if (std::getenv("BARYVIZ_ATOMIC_FILE_HELPER") == nullptr) return;
    struct sigaction mine {};
    mine.sa_handler = [](int) {};
    sigemptyset(&mine.sa_mask);
    ::sigaction(SIGTERM, &mine, nullptr);
    std::signal(SIGINT, SIG_IGN);
    std::signal(SIGHUP, SIG_DFL);
    Scratch dir;
    baryviz::write_file_atomically(dir.file("x"), "x");
    struct sigaction now {};
    ::sigaction(SIGTERM, nullptr, &now);
    CHECK((now.sa_handler == mine.sa_handler));
    ::sigaction(SIGINT, nullptr, &now);
    CHECK((now.sa_handler == SIG_IGN));
    ::sigaction(SIGHUP, nullptr, &now);
    CHECK((now.sa_handler != SIG_DFL));  // ours
    CHECK((now.sa_handler != SIG_IGN));
}

TEST_CASE("atomic_file: a host application's own handler, or SIG_IGN, is left in place") {
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        ::setenv("BARYVIZ_ATOMIC_FILE_HELPER", "1", 1);
        const char* argv[] = {"baryviz_tests_util", "--test-case=atomic_file helper: host handlers", "--minimal",
                              nullptr};
        ::execv("/proc/self/exe", const_cast<char* const*>(argv));
        ::_exit(127);
    }
    int status = 0;
    REQUIRE(::waitpid(child, &status, 0) == child);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
}

TEST_CASE("message: printable escapes control bytes and caps the length") {
    using baryviz::printable;
    CHECK(printable("plain text: 12 (a/b)") == "plain text: 12 (a/b)");
    CHECK(printable("a\nb\rc\td\x1b[31m") == "a\\x0ab\\x0dc\\x09d\\x1b[31m");
    CHECK(printable(std::string("nul\0byte", 8)) == "nul\\x00byte");
    CHECK(printable("caf\xc3\xa9 \xce\xbb") == "caf\xc3\xa9 \xce\xbb");     // UTF-8 kept
    CHECK(printable("\xc2\x9b" "2J") == "\\xc2\\x9b2J");                   // C1 CSI escaped
    CHECK(printable("\xff\xfe\x9b") == "\\xff\\xfe\\x9b");                 // not UTF-8
    CHECK(printable("\xe2\x80\xa8") == "\\xe2\\x80\\xa8");                 // U+2028 line separator
    CHECK(printable("\x7f") == "\\x7f");
    const std::string long_text(100000, 'z');
    const std::string cut = printable(long_text, 50);
    CHECK(cut.size() <= 60);
    CHECK(cut.substr(cut.size() - 3) == "...");
    CHECK(baryviz::quoted_text("a\nb") == "'a\\x0ab'");
    CHECK(baryviz::printable_message(std::string(1 << 20, '\n')).size() < baryviz::kMaxMessageBytes + 10);
}
