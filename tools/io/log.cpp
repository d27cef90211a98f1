#include "tools/io/log.hpp"

#include <spdlog/logger.h>
#include <spdlog/sinks/ostream_sink.h>

#include <array>
#include <atomic>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>

namespace courier {
namespace {

constexpr std::array<std::string_view, 6> kNames = {"trace", "debug", "info",
                                                    "warn",  "error", "off"};
// How a line names its level (spdlog's names: "warning", not "warn").
constexpr std::array<std::string_view, 5> kLabels = {"trace", "debug", "info", "warning", "error"};

spdlog::level::level_enum spdlog_level(LogLevel level) {
  switch (level) {
    case LogLevel::trace:
      return spdlog::level::trace;
    case LogLevel::debug:
      return spdlog::level::debug;
    case LogLevel::info:
      return spdlog::level::info;
    case LogLevel::warn:
      return spdlog::level::warn;
    case LogLevel::error:
      return spdlog::level::err;
    case LogLevel::off:
      break;
  }
  return spdlog::level::off;
}

// The current logger; replaced only by configure_log and reset_log, which
// the app calls before and after any worker thread runs.
struct Log {
  std::mutex mutex;
  std::shared_ptr<spdlog::logger> logger;
  std::atomic<int> level{static_cast<int>(LogLevel::warn)};
};

Log& the_log() {
  static Log log;
  return log;
}

std::shared_ptr<spdlog::logger> make_logger(LogLevel level, std::ostream& sink) {
  auto out = std::make_shared<spdlog::sinks::ostream_sink_mt>(sink, /*force_flush=*/true);
  auto logger = std::make_shared<spdlog::logger>("courier", std::move(out));
  logger->set_pattern("courier: %v");
  logger->set_level(spdlog_level(level));
  return logger;
}

// One line: newlines and other control characters written as \n, \xNN.
std::string one_line(std::string_view text) {
  constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n')
      out += "\\n";
    else if (byte < 32 || byte == 127)
      out += std::string("\\x") + kHex[byte >> 4] + kHex[byte & 15];
    else
      out += c;
  }
  return out;
}

}  // namespace

std::optional<LogLevel> parse_log_level(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (name == kNames[i]) return static_cast<LogLevel>(i);
  return std::nullopt;
}

void configure_log(LogLevel level, std::ostream& sink) {
  Log& log = the_log();
  const std::lock_guard lock(log.mutex);
  log.logger = make_logger(level, sink);
  log.level = static_cast<int>(level);
}

void reset_log() {
  Log& log = the_log();
  const std::lock_guard lock(log.mutex);
  log.logger.reset();
  log.level = static_cast<int>(LogLevel::warn);
}

bool log_enabled(LogLevel level) {
  return level != LogLevel::off && static_cast<int>(level) >= the_log().level.load();
}

namespace {
void write_line(LogLevel level, std::string_view label, std::string_view message) {
  Log& log = the_log();
  std::shared_ptr<spdlog::logger> logger;
  {
    const std::lock_guard lock(log.mutex);
    if (!log.logger) log.logger = make_logger(static_cast<LogLevel>(log.level.load()), std::cerr);
    logger = log.logger;
  }
  logger->log(spdlog_level(level), "{}: {}", label, one_line(message));
}
}  // namespace

void log_message(LogLevel level, std::string_view message) {
  if (!log_enabled(level)) return;
  write_line(level, kLabels[static_cast<std::size_t>(level)], message);
}

void log_note(std::string_view message) {
  if (log_enabled(LogLevel::warn)) write_line(LogLevel::warn, "note", message);
}

}  // namespace courier
