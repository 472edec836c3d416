// How much memory the machine can give us now, so that a factorisation that will not fit
// is refused with its estimate before it starts (instead of swapping or being killed).
#pragma once
#include <cstdint>
#include <string>

namespace ew {

// MemAvailable of /proc/meminfo [bytes]; 0 if it cannot be read (the check is then skipped).
std::uint64_t available_memory_bytes();

// The process's peak resident memory so far (VmHWM of /proc/self/status) [bytes]; 0 if unknown.
std::uint64_t peak_resident_bytes();

// "3.2 GB", "350 MB", "12 kB" (decimal units)
std::string format_bytes(double bytes);

}  // namespace ew
