#include "tools/scenario/yaml_reader.hpp"

#include "tools/io/text_file.hpp"

#include <yaml-cpp/eventhandler.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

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

// What yaml-cpp's node tree hides: a mapping key given twice (the tree keeps
// both pairs, but lookups see only the first) and a second document (Load
// reads only the first). Read from the parser's events, which name aliases
// without expanding them, so this never recurses and never revisits a node.
class StrictnessCheck : public YAML::EventHandler {
 public:
  explicit StrictnessCheck(const std::string& file) : file_(file) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      throw InputError(file_, mark.line + 1, mark.column + 1,
                       "a second YAML document starts here (a file holds one document)",
                       InputError::Kind::syntax);
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    node(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    open(mark, false);
  }
  void OnSequenceEnd() override { stack_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    open(mark, true);
  }
  void OnMapEnd() override { stack_.pop_back(); }

 private:
  struct Collection {
    bool map = false;
    std::string path;                        // dotted key path, as YamlReader::path() spells it
    bool at_key = true;                      // map: the next node is a key (else its value)
    std::string key;                         // map: the last scalar key
    std::size_t index = 0;                   // sequence: the next element's index
    std::map<std::string, YAML::Mark> keys;  // map: the scalar keys seen so far
  };

  // A node starts in the innermost collection; returns the path of a
  // collection that starts as this node.
  std::string node(const YAML::Mark& mark, const std::string* scalar) {
    if (stack_.empty()) return "";
    Collection& c = stack_.back();
    if (!c.map) return c.path + "[" + std::to_string(c.index++) + "]";
    if (!c.at_key) {
      c.at_key = true;
      return c.path.empty() ? c.key : c.path + "." + c.key;
    }
    c.at_key = false;
    c.key = scalar != nullptr ? *scalar : "?";
    if (scalar == nullptr) return c.path;  // a non-scalar key: allow_only reports it
    const auto [first, fresh] = c.keys.emplace(*scalar, mark);
    if (!fresh) {
      const std::string message = "key '" + *scalar + "' given twice (first at line " +
                                  std::to_string(first->second.line + 1) + ", column " +
                                  std::to_string(first->second.column + 1) + ")";
      throw InputError(file_, mark.line + 1, mark.column + 1,
                       c.path.empty() ? message : c.path + ": " + message,
                       InputError::Kind::syntax);
    }
    return c.path;
  }

  void open(const YAML::Mark& mark, bool map) {
    Collection c;
    c.map = map;
    c.path = node(mark, nullptr);
    stack_.push_back(std::move(c));
  }

  const std::string& file_;
  int documents_ = 0;
  std::vector<Collection> stack_;
};

}  // namespace

YamlReader YamlReader::parse(const std::string& text, const std::string& file) {
  try {
    YAML::Node root = YAML::Load(text);
    std::istringstream in(text);
    YAML::Parser parser(in);
    StrictnessCheck check(file);
    while (parser.HandleNextDocument(check)) {
    }
    return YamlReader(root, file, "");
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line + 1, e.mark.column + 1, "malformed YAML: " + e.msg,
                     InputError::Kind::syntax);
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
