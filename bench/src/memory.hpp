#pragma once
// Resident memory of this process, from /proc/self/status (Linux).
#include <string>

namespace baryviz::bench {

struct MemorySample {
    double rss_mib = 0;   // VmRSS: resident now
    double peak_mib = 0;  // VmHWM: the highest resident size since start or the last reset
};

MemorySample memory_now();

// Resets VmHWM to the current resident size (writes "5" to /proc/self/clear_refs, Linux ≥ 4.0),
// so that the next memory_now().peak_mib is the peak of what runs in between. False when the
// kernel refused (then the peak stays the process's peak since start).
bool reset_peak_memory();

}  // namespace baryviz::bench
