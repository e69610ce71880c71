#include "baryviz/util/atomic_file.hpp"

#include "baryviz/util/error.hpp"
#include "baryviz/util/message.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <mutex>
#include <ostream>
#include <streambuf>
#include <sys/stat.h>
#include <unistd.h>

namespace baryviz {

namespace {

// --- The registry of temporary files being written (async-signal-safe) ----------------------

constexpr std::size_t kMaxTemporaryPath = 4096;

// A slot is free (0), being filled or emptied by its owner (1), or lists a file (2). The handler
// unlinks the files of slots in state 2 only; an owner claims a slot with a compare-exchange.
struct PendingSlot {
    std::atomic<int> state{0};
    char path[kMaxTemporaryPath];
};
static_assert(std::atomic<int>::is_always_lock_free, "the signal registry needs lock-free atomics");

PendingSlot g_pending[kMaxPendingTemporaries];

constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void baryviz_cleanup_signal_handler(int sig) {
    const int saved = errno;
    remove_pending_temporaries();
    // SA_RESETHAND has restored SIG_DFL and SA_NODEFER leaves the signal unblocked: this raise
    // ends the process as the signal would have, now that no temporary file is left.
    errno = saved;
    ::raise(sig);
}

void install_cleanup_handlers_once() {
    static std::once_flag once;
    std::call_once(once, [] {
        for (const int sig : kCleanupSignals) {
            struct sigaction current {};
            if (::sigaction(sig, nullptr, &current) != 0) continue;
            const bool is_default = !(current.sa_flags & SA_SIGINFO) && current.sa_handler == SIG_DFL;
            if (!is_default) continue;  // ignored, or a host application's own handler: left alone
            struct sigaction ours {};
            ours.sa_handler = baryviz_cleanup_signal_handler;
            sigemptyset(&ours.sa_mask);
            ours.sa_flags = SA_RESETHAND | SA_NODEFER;
            ::sigaction(sig, &ours, nullptr);
        }
    });
}

// Lists `path` while it exists as a temporary file; a no-op when every slot is taken or the
// path is too long.
class PendingTemporary {
public:
    explicit PendingTemporary(const std::string& path) {
        if (path.size() >= kMaxTemporaryPath) return;
        for (PendingSlot& s : g_pending) {
            int expected = 0;
            if (!s.state.compare_exchange_strong(expected, 1, std::memory_order_acquire)) continue;
            std::memcpy(s.path, path.c_str(), path.size() + 1);
            s.state.store(2, std::memory_order_release);
            slot_ = &s;
            return;
        }
    }
    ~PendingTemporary() { release(); }
    PendingTemporary(const PendingTemporary&) = delete;
    PendingTemporary& operator=(const PendingTemporary&) = delete;
    // Called once the temporary file is renamed or removed.
    void release() {
        if (!slot_) return;
        slot_->state.store(1, std::memory_order_release);
        slot_->path[0] = '\0';
        slot_->state.store(0, std::memory_order_release);
        slot_ = nullptr;
    }

private:
    PendingSlot* slot_ = nullptr;
};

// --- Writing through a file descriptor ------------------------------------------------------

class FdStreamBuf : public std::streambuf {
public:
    explicit FdStreamBuf(int fd) : fd_(fd) { setp(buffer_, buffer_ + sizeof buffer_); }
    bool failed() const { return failed_; }
    int error() const { return error_; }

protected:
    int_type overflow(int_type c) override {
        if (!flush_buffer()) return traits_type::eof();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override { return flush_buffer() ? 0 : -1; }

private:
    bool flush_buffer() {
        const char* p = pbase();
        std::size_t left = static_cast<std::size_t>(pptr() - pbase());
        while (left > 0 && !failed_) {
            const ssize_t n = ::write(fd_, p, left);
            if (n < 0) {
                if (errno == EINTR) continue;
                failed_ = true;
                error_ = errno;
                break;
            }
            p += n;
            left -= static_cast<std::size_t>(n);
        }
        setp(buffer_, buffer_ + sizeof buffer_);
        return !failed_;
    }

    int fd_;
    bool failed_ = false;
    int error_ = 0;
    char buffer_[1 << 16];
};

std::atomic<unsigned long long> g_temporary_counter{0};

std::string prefix(const std::string& what) { return what.empty() ? std::string() : what + ": "; }

// Why `path` may not be replaced: "" when it is a regular file or does not exist.
std::string not_replaceable_reason(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        if (errno == ENOENT) return "";  // new (or a dangling symlink, which rename replaces)
        if (errno == ENOTDIR) return "a component of the path is not a directory";
        return std::strerror(errno);
    }
    if (S_ISREG(st.st_mode)) return "";
    if (S_ISDIR(st.st_mode)) return "is a directory";
    if (S_ISFIFO(st.st_mode)) return "is a FIFO, not a regular file";
    if (S_ISSOCK(st.st_mode)) return "is a socket, not a regular file";
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "is a device, not a regular file";
    return "is not a regular file";
}

std::string folder_of(const std::string& path) {
    const auto slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

}  // namespace

void remove_pending_temporaries() noexcept {
    for (PendingSlot& s : g_pending) {
        if (s.state.load(std::memory_order_acquire) == 2) ::unlink(s.path);
    }
}

void check_output_file(const std::string& what, const std::string& path) {
    if (path.empty()) throw InputError(prefix(what) + "empty file name");
    if (const std::string reason = not_replaceable_reason(path); !reason.empty()) {
        throw InputError(prefix(what) + "cannot write " + quoted_text(path) + ": " + reason);
    }
    const std::string dir = folder_of(path);
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
        throw InputError(prefix(what) + "cannot write " + quoted_text(path) + ": directory " + quoted_text(dir) +
                         " does not exist");
    }
    if (::access(dir.c_str(), W_OK) != 0) {
        throw InputError(prefix(what) + "cannot write " + quoted_text(path) + ": directory " + quoted_text(dir) +
                         " is not writable");
    }
}

void refuse_output_onto_inputs(const std::string& what, const std::string& path, const std::vector<NamedInput>& inputs) {
    struct stat out {};
    if (::stat(path.c_str(), &out) != 0) return;  // a new file is no input
    for (const NamedInput& input : inputs) {
        struct stat in {};
        if (::stat(input.path.c_str(), &in) != 0) continue;
        if (in.st_dev == out.st_dev && in.st_ino == out.st_ino) {
            throw InputError(prefix(what) + "refusing to write " + quoted_text(path) + ": it is the input " +
                             (input.what.empty() ? std::string() : input.what + " ") + quoted_text(input.path) +
                             " (choose another output file)");
        }
    }
}

void check_input_file(const std::string& what, const std::string& path) {
    struct stat st {};
    const std::string head = prefix(what) + "cannot read " + quoted_text(path) + ": ";
    if (path.empty()) throw InputError(prefix(what) + "empty file name");
    if (::stat(path.c_str(), &st) != 0) throw InputError(head + std::strerror(errno));
    if (S_ISREG(st.st_mode)) return;
    if (S_ISDIR(st.st_mode)) throw InputError(head + "is a directory");
    if (S_ISFIFO(st.st_mode)) throw InputError(head + "is a FIFO, not a regular file");
    if (S_ISSOCK(st.st_mode)) throw InputError(head + "is a socket, not a regular file");
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) throw InputError(head + "is a device, not a regular file");
    throw InputError(head + "not a regular file");
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& produce) {
    const auto fail = [&](const std::string& why) { return InputError("cannot write " + quoted_text(path) + ": " + why); };
    if (path.empty()) throw InputError("cannot write '': empty file name");
    if (const std::string reason = not_replaceable_reason(path); !reason.empty()) throw fail(reason);
    install_cleanup_handlers_once();

    const std::string temporary = path + ".tmp." + std::to_string(::getpid()) + "." +
                                  std::to_string(g_temporary_counter.fetch_add(1, std::memory_order_relaxed));
    // Listed before it exists, so that no signal can come between its creation and its listing.
    PendingTemporary pending(temporary);
    int fd = -1;
    do {
        fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    } while (fd < 0 && errno == EINTR);
    if (fd < 0) throw fail(std::strerror(errno));
    const auto discard = [&] {
        if (fd >= 0) ::close(fd);
        fd = -1;
        ::unlink(temporary.c_str());
        pending.release();
    };
    {
        FdStreamBuf buffer(fd);
        std::ostream out(&buffer);
        try {
            produce(out);
        } catch (...) {
            discard();
            throw;
        }
        out.flush();
        if (!out || buffer.failed()) {
            const int saved = buffer.error();
            discard();
            throw fail(saved == ENOSPC || saved == 0 ? std::string("write failed (disk full?)") : std::strerror(saved));
        }
    }
    if (::close(fd) != 0) {
        const int saved = errno;
        fd = -1;
        discard();
        throw fail(std::strerror(saved));
    }
    fd = -1;
    // The target may have changed while the content was produced.
    if (const std::string reason = not_replaceable_reason(path); !reason.empty()) {
        discard();
        throw fail(reason);
    }
    if (::rename(temporary.c_str(), path.c_str()) != 0) {
        const int saved = errno;
        discard();
        throw fail(std::strerror(saved));
    }
    pending.release();
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
    write_file_atomically(path, [&](std::ostream& out) { out.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

}  // namespace baryviz
