// print_to_pdf (browser.hpp): headless Chromium, run without a shell and with a time limit.
#include "browser.hpp"

#include "baryviz/util/atomic_file.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/util/message.hpp"

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace baryviz::cli {

namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The last line of Chromium's log worth showing: not its D-Bus complaints (no session bus in a
// container), not its "N bytes written" line.
std::string last_useful_line(const std::string& log) {
    std::istringstream in(log);
    std::string line, last;
    while (std::getline(in, line)) {
        if (line.empty() || line.find("dbus") != std::string::npos || line.find("D-Bus") != std::string::npos) continue;
        last = line;
    }
    return last;
}

// A fresh folder for the profile, the log and the unchecked PDF; removed by the destructor.
class TempFolder {
public:
    TempFolder() {
        std::string pattern = (fs::temp_directory_path() / "baryviz-chromium-XXXXXX").string();
        std::vector<char> buffer(pattern.begin(), pattern.end());
        buffer.push_back('\0');
        if (::mkdtemp(buffer.data()) == nullptr) {
            throw InputError("report: --pdf: cannot create a temporary folder: " + std::string(std::strerror(errno)));
        }
        path_ = buffer.data();
    }
    ~TempFolder() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

}  // namespace

void print_to_pdf(const std::string& chromium, const std::string& html_path, const std::string& pdf_path,
                  int timeout_seconds) {
    if (!is_executable_file(chromium)) {
        throw InputError("report: --pdf: " + quoted_text(chromium) + " is not an executable file");
    }
    const TempFolder temp;
    const fs::path printed = temp.path() / "report.pdf", log = temp.path() / "chromium.log";
    // file:// URL of the absolute path, every byte but [A-Za-z0-9/._~-] percent-encoded (a '#',
    // '?', '%' or space in a folder name must not end or change the path).
    std::string url = "file://";
    for (const unsigned char c : fs::absolute(html_path).lexically_normal().string()) {
        if (std::isalnum(c) || c == '/' || c == '.' || c == '_' || c == '~' || c == '-') {
            url += static_cast<char>(c);
        } else {
            static const char* hex = "0123456789ABCDEF";
            url += '%';
            url += hex[c >> 4];
            url += hex[c & 15];
        }
    }
    std::vector<std::string> args = {chromium,
                                     "--headless",
                                     "--no-sandbox",
                                     "--disable-gpu",
                                     "--no-pdf-header-footer",
                                     "--disable-quic",
                                     "--no-first-run",
                                     "--disable-background-networking",
                                     "--disable-component-update",
                                     "--disable-sync",
                                     "--user-data-dir=" + (temp.path() / "profile").string(),
                                     "--print-to-pdf=" + printed.string(),
                                     url};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    // Everything the child needs is ready before fork: after it, only async-signal-safe calls.
    const int null_in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (null_in < 0 || log_fd < 0) {
        if (null_in >= 0) ::close(null_in);
        if (log_fd >= 0) ::close(log_fd);
        throw InputError("report: --pdf: cannot open a log file in " + quoted_text(temp.path().string()));
    }
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::setpgid(0, 0);  // its own group: the timeout kills Chromium's helper processes too
        ::dup2(null_in, 0);
        ::dup2(log_fd, 1);
        ::dup2(log_fd, 2);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    ::close(null_in);
    ::close(log_fd);
    if (pid < 0) throw InputError("report: --pdf: cannot start " + quoted_text(chromium) + ": " + std::strerror(errno));
    ::setpgid(pid, pid);  // also here: whichever of the two runs first

    // Wait (without reaping, WNOWAIT) until it exits or the time is up; then kill its group --
    // helpers it left behind, or everything on a timeout -- while its pid still names the group,
    // and only then reap it.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_seconds);
    bool timed_out = false;
    for (;;) {
        siginfo_t info{};
        const int r = ::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT);
        if (r == 0 && info.si_pid == pid) break;
        if (r < 0 && errno != EINTR) break;
        if (std::chrono::steady_clock::now() >= deadline) {
            timed_out = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ::kill(-pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }

    if (timed_out) {
        throw InputError("report: --pdf: " + quoted_text(chromium) + " did not finish within " +
                         std::to_string(timeout_seconds) + " s (killed); no PDF written");
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        const std::string how = WIFEXITED(status) ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                                  : "was killed by signal " + std::to_string(WTERMSIG(status));
        const std::string line = last_useful_line(read_all(log));
        throw InputError("report: --pdf: " + quoted_text(chromium) + " " + how + "; no PDF written" +
                         (line.empty() ? std::string() : ": " + printable(line)));
    }
    std::error_code error;
    if (!fs::is_regular_file(printed, error)) {
        throw InputError("report: --pdf: " + quoted_text(chromium) + " wrote no PDF");
    }
    const std::string bytes = read_all(printed);
    if (bytes.rfind("%PDF-", 0) != 0) {
        throw InputError("report: --pdf: " + quoted_text(chromium) + " wrote a file that is not a PDF; no PDF written");
    }
    write_file_atomically(pdf_path, bytes);
}

}  // namespace baryviz::cli
