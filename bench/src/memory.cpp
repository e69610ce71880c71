// Resident memory from /proc/self/status (memory.hpp).
#include "memory.hpp"

#include <fstream>
#include <sstream>

namespace baryviz::bench {

namespace {

double field_mib(const std::string& status, const std::string& name) {
    const std::size_t at = status.find(name + ":");
    if (at == std::string::npos) return 0.0;
    std::istringstream in(status.substr(at + name.size() + 1));
    double kib = 0.0;
    in >> kib;
    return kib / 1024.0;
}

}  // namespace

MemorySample memory_now() {
    std::ifstream in("/proc/self/status");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string status = buffer.str();
    return {field_mib(status, "VmRSS"), field_mib(status, "VmHWM")};
}

bool reset_peak_memory() {
    std::ofstream out("/proc/self/clear_refs");
    if (!out) return false;
    out << "5\n";
    out.flush();
    return static_cast<bool>(out);
}

}  // namespace baryviz::bench
