#include "tools/scenario/number_table.hpp"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>

namespace courier {
namespace {

// The text's lines, without their line breaks.
std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    const std::size_t stop = end == std::string_view::npos ? text.size() : end;
    lines.push_back(text.substr(begin, stop - begin));
    begin = stop + 1;
  }
  return lines;
}

bool is_space(char c) { return c == ' ' || c == '\r'; }

std::string_view trim_end(std::string_view s) {
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// "[1, 2.5, 3e-05]" and nothing after it: the numbers, when each is one that
// yaml-cpp reads the same way (finite, plain decimal: what from_chars takes
// whole between the separators).
bool integer_literal(std::string_view s) {
  if (s.starts_with('-')) s.remove_prefix(1);
  if (s.empty() || (s.front() == '0' && s.size() > 1)) return false;
  return s.find_first_not_of("0123456789") == std::string_view::npos;
}

std::optional<NumberRow> flow_numbers(std::string_view s) {
  s = trim_end(s);
  if (s.size() < 2 || s.front() != '[' || s.back() != ']') return std::nullopt;
  s = s.substr(1, s.size() - 2);
  NumberRow row;
  std::size_t i = 0;
  auto skip = [&] {
    while (i < s.size() && s[i] == ' ') ++i;
  };
  skip();
  if (i == s.size()) return row;
  while (true) {
    double value = 0;
    const auto [end, error] = std::from_chars(s.data() + i, s.data() + s.size(), value);
    if (error != std::errc() || !std::isfinite(value)) return std::nullopt;
    const auto stop = static_cast<std::size_t>(end - s.data());
    row.values.push_back(value);
    row.integer.push_back(integer_literal(s.substr(i, stop - i)));
    i = stop;
    skip();
    if (i == s.size()) return row;
    if (s[i] != ',') return std::nullopt;
    ++i;
    skip();
    if (i == s.size()) return std::nullopt;  // "[1, ]"
  }
}

int indent_of(std::string_view line) {
  int n = 0;
  while (static_cast<std::size_t>(n) < line.size() && line[static_cast<std::size_t>(n)] == ' ') ++n;
  return n;
}

bool blank_or_comment(std::string_view line) {
  line = trim_end(line);
  const std::size_t first = line.find_first_not_of(' ');
  return first == std::string_view::npos || line[first] == '#';
}

// The table whose rows start at lines[first]; `end` is set one past its last
// row. Nothing when the rows are not all in calibrate's form, or when a line
// after them could still belong to the table.
std::optional<NumberTable> read_table(const std::vector<std::string_view>& lines, std::size_t first,
                                      std::size_t& end) {
  constexpr std::string_view open3 = "    - - ", more3 = "      - ", row2 = "    - ";
  NumberTable table;
  std::size_t i = first;
  for (; i < lines.size(); ++i) {
    const std::string_view line = lines[i];
    int depth = 0;
    std::string_view rest;
    bool opens = false;
    if (line.starts_with(open3)) {
      depth = 3, opens = true, rest = line.substr(open3.size());
    } else if (line.starts_with(more3)) {
      depth = 3, rest = line.substr(more3.size());
    } else if (line.starts_with(row2)) {
      depth = 2, opens = true, rest = line.substr(row2.size());
    } else {
      break;
    }
    if (table.depth != 0 && table.depth != depth) return std::nullopt;
    if (!opens && table.groups.empty()) return std::nullopt;
    table.depth = depth;
    std::optional<NumberRow> row = flow_numbers(rest);
    if (!row) return std::nullopt;
    if (opens) table.groups.emplace_back();
    table.groups.back().push_back(std::move(*row));
  }
  if (table.groups.empty()) return std::nullopt;
  end = i;
  // YAML lets comments and blank lines sit inside a block list: the table
  // has ended only where the next content is indented less than its rows.
  for (; i < lines.size(); ++i)
    if (!blank_or_comment(lines[i]))
      return indent_of(lines[i]) <= 2 ? std::optional(table) : std::nullopt;
  return table;
}

// "NAME:" with nothing after it (but spaces): NAME, else empty.
std::string_view bare_key(std::string_view line) {
  line = trim_end(line);
  if (line.size() < 2 || line.back() != ':') return {};
  line.remove_suffix(1);
  if (line.find_first_of(" #:'\"{}[],&*!|>%@`") != std::string_view::npos) return {};
  return line;
}

}  // namespace

std::map<std::string, NumberTable> lift_number_tables(
    std::string& text, std::initializer_list<std::string_view> keys) {
  const std::vector<std::string_view> lines = split_lines(text);
  std::map<std::string, NumberTable> tables;
  std::vector<std::pair<std::size_t, std::size_t>> lifted;  // [first, end) line ranges
  std::string_view section;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = lines[i];
    if (blank_or_comment(line)) continue;
    if (line.front() != ' ') {
      section = bare_key(line);
      continue;
    }
    if (section.empty() || indent_of(line) != 2) continue;
    const std::string_view key = bare_key(line.substr(2));
    if (key.empty()) continue;
    const std::string name = std::string(section) + "." + std::string(key);
    bool wanted = false;
    for (std::string_view k : keys) wanted = wanted || k == name;
    if (!wanted || tables.count(name)) continue;
    std::size_t end = 0;
    if (std::optional<NumberTable> table = read_table(lines, i + 1, end)) {
      tables.emplace(name, std::move(*table));
      lifted.emplace_back(i + 1, end);
      i = end - 1;
    }
  }
  if (lifted.empty()) return tables;
  // Blank the lifted rows, keeping a line break for each.
  std::string rest;
  rest.reserve(text.size());
  std::size_t next = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const bool blank = next < lifted.size() && i >= lifted[next].first && i < lifted[next].second;
    if (!blank) rest.append(lines[i]);
    if (next < lifted.size() && i + 1 == lifted[next].second) ++next;
    if (i + 1 < lines.size() || text.ends_with('\n')) rest.push_back('\n');
  }
  text = std::move(rest);
  return tables;
}

}  // namespace courier
