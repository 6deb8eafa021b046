#include "core/log.hpp"

#include <atomic>
#include <iostream>

namespace floes::log {
namespace {
std::atomic<Level> g_level{Level::Info};
}

void set_level(Level l) { g_level = l; }
Level level() { return g_level; }
void info(const std::string& m) {
  if (g_level >= Level::Info) std::cerr << "floes: " << m << "\n";
}
void warn(const std::string& m) { std::cerr << "floes: warning: " << m << "\n"; }
void debug(const std::string& m) {
  if (g_level >= Level::Debug) std::cerr << "floes: debug: " << m << "\n";
}

}  // namespace floes::log
