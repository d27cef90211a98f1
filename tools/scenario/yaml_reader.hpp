// Strict, located access to a YAML document: every value read is checked for
// type and range, every mapping for unknown keys, and every failure becomes a
// courier::InputError naming the file, line and column and what was expected.
//
// Why: a typo in a scenario ("obstacle_densty") must be an error, never a
// silent fall-back to a default.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include "sim/input_error.hpp"

namespace courier {

class YamlReader {
 public:
  // Parses `text`; `file` names it in messages. Throws InputError (kind
  // syntax) on bad YAML, on a mapping key given twice at any depth (located at
  // the second, naming the first) and on a second document: a `---` after the
  // first document is an error even when nothing follows it (an empty
  // trailing document is a truncated or concatenated file more often than
  // intent). A leading `---` and a closing `...` are fine.
  static YamlReader parse(const std::string& text, const std::string& file);
  // The whole text of a file, through tools/io (capped at kMaxYamlBytes,
  // devices refused). Throws InputError when missing or unreadable.
  static std::string read_file(const std::string& path);
  // Reads and parses a file. Throws InputError when missing or unreadable.
  static YamlReader load(const std::string& path);

  YamlReader(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }
  // Dotted key path of this node ("world.size"), for messages.
  const std::string& path() const { return path_; }

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  std::size_t size() const { return node_.size(); }

  // Mapping access. Preconditions are checked: not a map -> InputError.
  void expect_map() const;
  void expect_sequence() const;
  // Unknown keys (not in `allowed`) are errors.
  void allow_only(std::initializer_list<std::string_view> allowed) const;
  bool has(std::string_view key) const;
  YamlReader operator[](std::string_view key) const;  // required: missing -> InputError
  YamlReader at(std::size_t i) const;                 // sequence element

  // Scalars; the range checks are inclusive and name the key on failure.
  double as_double() const;
  double as_double(double min, double max) const;
  long long as_int(long long min, long long max) const;
  std::uint64_t as_uint64() const;
  bool as_bool() const;
  std::string as_string() const;

  // An error located at this node.
  [[noreturn]] void fail(const std::string& message) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace courier
