#include "tools/scenario/yaml_reader.hpp"

#include "tools/io/text_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace courier {
namespace {

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Null:
      return "nothing";
    default:
      return "an undefined value";
  }
}

}  // namespace

YamlReader YamlReader::parse(const std::string& text, const std::string& file) {
  try {
    YAML::Node root = YAML::Load(text);
    return YamlReader(root, file, "");
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line + 1, e.mark.column + 1, "malformed YAML: " + e.msg);
  }
}

std::string YamlReader::read_file(const std::string& path) {
  return read_text_file(path, "YAML file", kMaxYamlBytes);
}

YamlReader YamlReader::load(const std::string& path) { return parse(read_file(path), path); }

void YamlReader::fail(const std::string& message) const {
  const YAML::Mark mark = node_.Mark();
  const int line = mark.line >= 0 ? mark.line + 1 : 0;
  const int column = mark.column >= 0 ? mark.column + 1 : 0;
  throw InputError(file_, line, column, path_.empty() ? message : path_ + ": " + message);
}

void YamlReader::expect_map() const {
  if (!node_.IsMap()) fail("expected a mapping, got " + describe(node_));
}

void YamlReader::expect_sequence() const {
  if (!node_.IsSequence()) fail("expected a list, got " + describe(node_));
}

void YamlReader::allow_only(std::initializer_list<std::string_view> allowed) const {
  expect_map();
  for (const auto& entry : node_) {
    const YamlReader key(entry.first, file_, path_);
    if (!entry.first.IsScalar()) key.fail("expected a key name, got " + describe(entry.first));
    const std::string name = entry.first.Scalar();
    bool known = false;
    std::string list;
    for (std::string_view a : allowed) {
      known = known || a == name;
      list += (list.empty() ? "" : ", ") + std::string(a);
    }
    if (!known) key.fail("unknown key '" + name + "' (expected one of: " + list + ")");
  }
}

bool YamlReader::has(std::string_view key) const {
  expect_map();
  return static_cast<bool>(node_[std::string(key)]);
}

YamlReader YamlReader::operator[](std::string_view key) const {
  expect_map();
  const std::string name(key);
  const std::string child_path = path_.empty() ? name : path_ + "." + name;
  YAML::Node child = node_[name];
  if (!child) fail("missing required key '" + name + "'");
  return YamlReader(child, file_, child_path);
}

YamlReader YamlReader::at(std::size_t i) const {
  expect_sequence();
  return YamlReader(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
}

double YamlReader::as_double() const {
  if (!node_.IsScalar()) fail("expected a number, got " + describe(node_));
  double value = 0;
  try {
    value = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("expected a number, got " + describe(node_));
  }
  if (!std::isfinite(value)) fail("expected a finite number, got " + describe(node_));
  return value;
}

double YamlReader::as_double(double min, double max) const {
  const double value = as_double();
  if (value < min || value > max) {
    std::ostringstream m;
    m << "expected a number in [" << min << ", " << max << "], got " << node_.Scalar();
    fail(m.str());
  }
  return value;
}

long long YamlReader::as_int(long long min, long long max) const {
  if (!node_.IsScalar()) fail("expected an integer, got " + describe(node_));
  long long value = 0;
  try {
    value = node_.as<long long>();
  } catch (const YAML::Exception&) {
    fail("expected an integer, got " + describe(node_));
  }
  if (value < min || value > max) {
    fail("expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
         node_.Scalar());
  }
  return value;
}

std::uint64_t YamlReader::as_uint64() const {
  if (!node_.IsScalar()) fail("expected a non-negative integer, got " + describe(node_));
  const std::string& s = node_.Scalar();
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
    fail("expected a non-negative integer, got " + describe(node_));
  try {
    return node_.as<std::uint64_t>();
  } catch (const YAML::Exception&) {
    fail("expected a non-negative integer below 2^64, got " + describe(node_));
  }
}

bool YamlReader::as_bool() const {
  if (!node_.IsScalar()) fail("expected true or false, got " + describe(node_));
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    fail("expected true or false, got " + describe(node_));
  }
}

std::string YamlReader::as_string() const {
  if (!node_.IsScalar()) fail("expected a string, got " + describe(node_));
  return node_.Scalar();
}

}  // namespace courier
