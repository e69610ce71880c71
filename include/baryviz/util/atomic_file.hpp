#pragma once
// Writing output files so that a failure never leaves a half-written one, and never destroys
// anything that is not an earlier output.
//
// write_file_atomically(path, ...):
//   * Only ever replaces a regular file or creates a new one. A path that names a directory, a
//     FIFO, a socket, a character or block device (also through a symlink: `-o /dev/null`, or a
//     link to it) is refused with an InputError before anything is produced, and checked again
//     just before the rename; so even as root /dev/null is never replaced by a regular file.
//   * The content goes to a temporary file "<path>.tmp.<pid>.<n>" in the same directory, where
//     <n> comes from a process-wide atomic counter: two threads (or two calls) writing the same
//     path never share a temporary file. It is created with O_CREAT | O_EXCL (never follows or
//     truncates something already there), mode 0666 less the umask, written, flushed, closed and
//     then renamed over <path> (rename(2) is atomic within a file system: readers see the old
//     file or the new one, never a mixture). A symlink at <path> is replaced by the file, its
//     target is left alone.
//   * On any error (the producer throws, a write fails, the rename fails) the temporary file is
//     removed and an InputError naming <path> is thrown (the producer's own exception is
//     rethrown as it is).
//   * SIGINT, SIGTERM and SIGHUP during a write leave no temporary file: every temporary file
//     being written is listed in a small async-signal-safe registry (a fixed array of
//     kMaxPendingTemporaries path buffers, each claimed and released with an atomic flag; no
//     allocation, no lock). The first write installs, once per process and for each of those
//     signals whose disposition is still SIG_DFL, a handler that unlinks the listed files, resets
//     the signal to SIG_DFL and re-raises it, so the process still dies of that signal (exit
//     status 128 + N in a shell). A signal that is ignored (SIG_IGN, e.g. under nohup) or that a
//     host application handles itself is left alone: such an application can call
//     remove_pending_temporaries() from its own handler. When more than kMaxPendingTemporaries
//     writes are in flight at once, the extra ones are simply not listed (they are still atomic;
//     only a signal during them could leave their temporary file). SIGKILL and power loss can
//     always leave a "*.tmp.*" file; never a half-written <path>.
//
// Before any work, the commands also call check_output_file (the output's type and folder) and
// refuse_output_onto_inputs (an output that is one of the command's inputs, by filesystem
// identity), so that `baryviz render mesh.obj -o mesh.obj` fails at once and leaves mesh.obj
// alone; and check_input_file on each file they read (a directory or a FIFO is refused rather
// than read, or waited on forever).
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace baryviz {

// Writes bytes produced by `produce` (which streams into the given std::ostream) to `path`.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& produce);

// Convenience overload for content already in memory.
void write_file_atomically(const std::string& path, std::string_view bytes);

// Throws InputError("<what>: cannot write '<path>': ...") unless `path` is non-empty, is a
// regular file or does not exist, and its folder exists and is writable. `what` names the flag
// ("-o"); empty: the message starts at "cannot write".
void check_output_file(const std::string& what, const std::string& path);

// An input of a command, for refuse_output_onto_inputs: its path and what names it ("MESH",
// "--vertex-data").
struct NamedInput {
    std::string what;
    std::string path;
};

// Throws InputError when the output `path` (of flag `what`) exists and is the same file as one of
// `inputs` (same st_dev and st_ino after following symlinks, so "./x", "x", a symlink or a hard
// link to it all count). Inputs that do not exist are skipped (their reader reports them).
void refuse_output_onto_inputs(const std::string& what, const std::string& path, const std::vector<NamedInput>& inputs);

// Throws InputError("<what>: cannot read '<path>': ...") when `path` does not exist, is a
// directory, or is not a regular file (a FIFO, a socket, a device such as /dev/zero: reading one
// could block or never end).
void check_input_file(const std::string& what, const std::string& path);

// How many temporary files the signal registry can list at once.
inline constexpr std::size_t kMaxPendingTemporaries = 64;

// Unlinks every temporary file that is being written right now. Async-signal-safe: for a host
// application's own SIGINT/SIGTERM handler (ours is not installed over one).
void remove_pending_temporaries() noexcept;

}  // namespace baryviz
