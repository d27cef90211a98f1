#include "sim/map_file.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <system_error>

#include "sim/input_error.hpp"

namespace courier {

namespace {

// Lines of a text, numbered from 1, with a trailing '\r' removed.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}

  std::optional<std::string_view> next() {
    if (pos_ >= text_.size()) return std::nullopt;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++number_;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
  }
  int number() const { return number_; }  // of the line last returned

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

bool all_blank(std::string_view line) {
  for (const char c : line) {
    if (!is_blank(c)) return false;
  }
  return true;
}

// Whitespace-separated words of a header line.
std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

template <class T>
std::optional<T> parse_number(std::string_view word) {
  T value{};
  const char* end = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(word.data(), end, value);
  if (ec != std::errc{} || ptr != end || word.empty()) return std::nullopt;
  return value;
}

constexpr char kHex[] = "0123456789abcdef";

// A printable rendering of one byte: 'c', or "byte 0xNN" for control and
// non-ASCII bytes.
std::string describe(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte > 32 && byte < 127) return std::string("'") + c + "'";
  return std::string("byte 0x") + kHex[byte >> 4] + kHex[byte & 15];
}

// Text quoted for a one-line message: at most 40 bytes, control and
// non-ASCII bytes written as \xNN (a stray '\r' must not break the line).
std::string quoted(std::string_view text) {
  constexpr std::size_t kMax = 40;
  std::string out = "'";
  for (const char c : text.substr(0, kMax)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 32 && byte < 127) {
      out += c;
    } else {
      out += std::string("\\x") + kHex[byte >> 4] + kHex[byte & 15];
    }
  }
  if (text.size() > kMax) out += "...";
  return out + "'";
}

bool is_terrain(char c) { return c > 32 && c < 127; }
bool is_free_terrain(char c) { return c == '.' || c == 'G' || c == 'S'; }

// "height N" or "width N" with 1 <= N <= kMaxGridSide.
void parse_dimension(std::string_view line, int line_number, const std::string& name,
                     std::optional<int>& height, std::optional<int>& width) {
  const auto w = words(line);
  const bool is_height = !w.empty() && w[0] == "height";
  const bool is_width = !w.empty() && w[0] == "width";
  std::optional<int>& slot = is_height ? height : width;
  if (w.size() != 2 || (!is_height && !is_width) || slot) {
    throw InputError(name, line_number, 0,
                     "expected 'height H' and 'width W' on lines 2 and 3, got " + quoted(line));
  }
  const auto value = parse_number<long long>(w[1]);
  if (!value || *value < 1 || *value > kMaxGridSide) {
    throw InputError(name, line_number, 0,
                     std::string(w[0]) + " must be an integer in 1.." +
                         std::to_string(kMaxGridSide) + ", got " + quoted(w[1]));
  }
  slot = static_cast<int>(*value);
}

}  // namespace

Grid parse_map(std::string_view text, const std::string& name) {
  LineReader lines(text);
  const auto type = lines.next();
  if (!type) throw InputError(name, 1, 0, "empty file, expected the header line 'type octile'");
  const auto type_words = words(*type);
  if (type_words.size() != 2 || type_words[0] != "type") {
    throw InputError(name, 1, 0, "expected the header line 'type octile', got " + quoted(*type));
  }
  std::optional<int> height, width;
  for (int i = 0; i < 2; ++i) {
    const auto line = lines.next();
    if (!line) {
      throw InputError(name, lines.number() + 1, 0,
                       "file ends in the header, expected 'height H' and 'width W'");
    }
    parse_dimension(*line, lines.number(), name, height, width);
  }
  const auto cells = static_cast<std::size_t>(*height) * static_cast<std::size_t>(*width);
  if (cells > kMaxGridCells) {
    throw InputError(name, lines.number(), 0,
                     "map of " + std::to_string(*width) + "x" + std::to_string(*height) +
                         " cells is too large (limit " + std::to_string(kMaxGridCells) + " cells)");
  }
  const auto map_line = lines.next();
  if (!map_line || words(*map_line) != std::vector<std::string_view>{"map"}) {
    throw InputError(name, lines.number() + (map_line ? 0 : 1), 0,
                     "expected the header line 'map'" +
                         (map_line ? ", got " + quoted(*map_line) : std::string(", file ends")));
  }

  // Validate every row before allocating the grid.
  std::vector<std::string_view> rows;
  rows.reserve(static_cast<std::size_t>(*height));
  for (int y = 0; y < *height; ++y) {
    const auto row = lines.next();
    if (!row) {
      throw InputError(name, lines.number() + 1, 0,
                       "expected " + std::to_string(*height) + " map rows, file ends after " +
                           std::to_string(y));
    }
    const std::size_t checked = std::min(row->size(), static_cast<std::size_t>(*width));
    for (std::size_t x = 0; x < checked; ++x) {
      if (!is_terrain((*row)[x])) {
        throw InputError(name, lines.number(), static_cast<int>(x) + 1,
                         "unexpected " + describe((*row)[x]) +
                             " in map row, expected a terrain character such as '.' or '@'");
      }
    }
    if (row->size() != static_cast<std::size_t>(*width)) {
      throw InputError(name, lines.number(), static_cast<int>(checked) + 1,
                       "map row has " + std::to_string(row->size()) + " characters, expected " +
                           std::to_string(*width));
    }
    rows.push_back(*row);
  }
  while (const auto extra = lines.next()) {
    if (!all_blank(*extra)) {
      throw InputError(
          name, lines.number(), 0,
          "unexpected text after the " + std::to_string(*height) + " map rows: " + quoted(*extra));
    }
  }

  Grid grid(*width, *height);
  for (int y = 0; y < *height; ++y) {
    for (int x = 0; x < *width; ++x) {
      if (!is_free_terrain(rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)])) {
        grid.set_blocked({x, y}, true);
      }
    }
  }
  return grid;
}

std::string format_map(const Grid& grid) {
  std::string out = "type octile\nheight " + std::to_string(grid.height()) + "\nwidth " +
                    std::to_string(grid.width()) + "\nmap\n";
  out.reserve(out.size() + grid.size() + static_cast<std::size_t>(grid.height()));
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) out += grid.blocked({x, y}) ? '@' : '.';
    out += '\n';
  }
  return out;
}

std::vector<ScenProblem> parse_scen(std::string_view text, const std::string& name) {
  LineReader lines(text);
  const auto version = lines.next();
  if (!version) throw InputError(name, 1, 0, "empty file, expected 'version 1'");
  const auto version_words = words(*version);
  if (version_words.size() != 2 || version_words[0] != "version" ||
      (version_words[1] != "1" && version_words[1] != "1.0")) {
    throw InputError(name, 1, 0, "expected 'version 1', got " + quoted(*version));
  }
  std::vector<ScenProblem> problems;
  while (const auto line = lines.next()) {
    if (all_blank(*line)) continue;
    std::vector<std::string_view> fields;
    std::vector<int> columns;
    for (std::size_t start = 0;;) {
      const std::size_t tab = line->find('\t', start);
      fields.push_back(line->substr(start, tab == std::string_view::npos ? tab : tab - start));
      columns.push_back(static_cast<int>(start) + 1);
      if (tab == std::string_view::npos) break;
      start = tab + 1;
    }
    if (fields.size() != 9) {
      throw InputError(name, lines.number(), 0,
                       "expected 9 TAB-separated fields (bucket map width height start_x "
                       "start_y goal_x goal_y optimal_length), found " +
                           std::to_string(fields.size()));
    }
    const auto integer = [&](std::size_t i, const char* what, long long lo, long long hi) {
      const auto value = parse_number<long long>(fields[i]);
      if (!value || *value < lo || *value > hi) {
        throw InputError(name, lines.number(), columns[i],
                         std::string(what) + " must be an integer in " + std::to_string(lo) + ".." +
                             std::to_string(hi) + ", got " + quoted(fields[i]));
      }
      return static_cast<int>(*value);
    };
    ScenProblem p;
    p.bucket = integer(0, "bucket", 0, 1 << 30);
    p.map = std::string(fields[1]);
    if (p.map.empty()) throw InputError(name, lines.number(), columns[1], "empty map name");
    p.width = integer(2, "map_width", 1, kMaxGridSide);
    p.height = integer(3, "map_height", 1, kMaxGridSide);
    p.start = {integer(4, "start_x", 0, p.width - 1), integer(5, "start_y", 0, p.height - 1)};
    p.goal = {integer(6, "goal_x", 0, p.width - 1), integer(7, "goal_y", 0, p.height - 1)};
    const auto length = parse_number<double>(fields[8]);
    if (!length || !std::isfinite(*length) || *length < 0) {
      throw InputError(name, lines.number(), columns[8],
                       "optimal_length must be a non-negative number, got " + quoted(fields[8]));
    }
    p.optimal_length = *length;
    problems.push_back(std::move(p));
  }
  return problems;
}

}  // namespace courier
