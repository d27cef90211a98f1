// Bad input as a value: which file, where in it, and what was expected.
//
// Loaders of user files (maps, scenarios, profiles, TSPLIB) report problems
// with this type; the CLI prints `what()` on one line and exits with status 2.
// Programmer errors are asserts, never InputErrors.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace courier {

class InputError : public std::runtime_error {
 public:
  // What went wrong, for code that must tell errors apart (the soak, tests):
  // nothing branches on the wording of a message.
  enum class Kind {
    value,         // well-formed, but a value is out of range or inconsistent (the default)
    file,          // the file is missing, a directory, a device, unreadable or too long
    syntax,        // malformed text: YAML, a map, TSPLIB; unknown or repeated keys
    usage,         // a command-line argument
    uncalibrated,  // no calibrated model covers the input (e.g. a tour model for this n)
    world,         // the world cannot hold the scenario (too few free connected cells)
  };

  // line and column count from 1; 0 means "not applicable" and is omitted.
  InputError(std::string file, int line, int column, const std::string& message,
             Kind kind = Kind::value)
      : std::runtime_error(format(file, line, column, message)),
        file_(std::move(file)),
        line_(line),
        column_(column),
        kind_(kind) {}

  Kind kind() const { return kind_; }

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  static std::string format(const std::string& file, int line, int column,
                            const std::string& message) {
    // Built with append(): g++ 12 -O3 warns falsely (-Wrestrict) on "x" + string.
    std::string where = file;
    if (line > 0) where.append(":").append(std::to_string(line));
    if (line > 0 && column > 0) where.append(":").append(std::to_string(column));
    if (where.empty()) return message;
    return where.append(": ").append(message);
  }

  std::string file_;
  int line_ = 0;
  int column_ = 0;
  Kind kind_ = Kind::value;
};

}  // namespace courier
