// Where a benchmark ran: CPU, compiler, commit, memory.
#pragma once

#include <string>

namespace slopesph::bench {

std::string cpu_model();     // "model name" of /proc/cpuinfo
std::string compiler();      // compiler and version the bench was built with
std::string git_commit();    // commit of the compiled code, "-dirty" if it had local changes
double peak_memory_bytes();  // peak resident set size of this process so far
double load_average();       // 1-minute load average, the machine is shared

}  // namespace slopesph::bench
