#pragma once
// Minimal leveled logging to stderr. Physics kernels never log (ARCHITECTURE: no I/O there).
#include <string>

namespace floes::log {

enum class Level { Quiet = 0, Info = 1, Debug = 2 };
void set_level(Level level);
Level level();
void info(const std::string& message);
void warn(const std::string& message);
void debug(const std::string& message);

}  // namespace floes::log
