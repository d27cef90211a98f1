// The log: diagnostics for people, on stderr, through spdlog.
//
// Levels, from the most to the least verbose: trace, debug (every kernel
// event of `courier run`), info (what a run is about to do), warn (doubtful
// input: too few calibration legs, a profile used outside what it was
// measured on), error, off. The default is warn; `courier --log-level L` or
// the environment variable COURIER_LOG_LEVEL chooses another.
//
// Each message is one line, "courier: warning: ..." (control characters
// escaped), never on stdout, so `--json` output stays the same at any level.
// Errors that end the program are not logged: the app prints them itself
// (one line, exit 2 or 1). Safe to call from worker threads.
#pragma once

#include <fmt/format.h>

#include <iosfwd>
#include <optional>
#include <string_view>
#include <utility>

namespace courier {

enum class LogLevel { trace, debug, info, warn, error, off };

// "trace", "debug", "info", "warn", "error", "off"; nullopt for anything else.
std::optional<LogLevel> parse_log_level(std::string_view name);
inline constexpr std::string_view kLogLevelNames = "trace, debug, info, warn, error, off";

// Messages at `level` and above go to `sink` from now on (the app passes its
// stderr). Until then: warn and above, to std::cerr. `sink` must outlive the
// log's use; reset_log() returns to the default.
void configure_log(LogLevel level, std::ostream& sink);
void reset_log();

// Whether a message at `level` would be written: test it before building an
// expensive message.
bool log_enabled(LogLevel level);

void log_message(LogLevel level, std::string_view message);
// "courier: note: ...": something a person should know that is not doubtful
// input (the first use of a world's calibration, minutes long), written at
// the default level and hidden from `--log-level error` up.
void log_note(std::string_view message);

template <typename... Args>
void log_at(LogLevel level, fmt::format_string<Args...> format, Args&&... args) {
  if (log_enabled(level)) log_message(level, fmt::format(format, std::forward<Args>(args)...));
}
template <typename... Args>
void log_warn(fmt::format_string<Args...> format, Args&&... args) {
  log_at(LogLevel::warn, format, std::forward<Args>(args)...);
}
template <typename... Args>
void log_info(fmt::format_string<Args...> format, Args&&... args) {
  log_at(LogLevel::info, format, std::forward<Args>(args)...);
}
template <typename... Args>
void log_debug(fmt::format_string<Args...> format, Args&&... args) {
  log_at(LogLevel::debug, format, std::forward<Args>(args)...);
}

}  // namespace courier
