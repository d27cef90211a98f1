#include "tools/scenario/tsplib.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>

#include "sim/input_error.hpp"
#include "tools/io/text_file.hpp"

namespace courier {
namespace {

struct Token {
  std::string_view text;
  int line;
  int column;  // from 1
};

struct Line {
  int number;
  std::string text;
  std::vector<Token> tokens;  // views into text
};

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

bool is_keyword(const Token& t) {
  const char c = t.text.front();
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

// The file as lines of tokens, and a cursor over the tokens of a section.
class Reader {
 public:
  Reader(std::istream& in, std::string file) : file_(std::move(file)) {
    std::string text;
    for (int number = 1; std::getline(in, text); ++number) {
      if (!text.empty() && text.back() == '\r') text.pop_back();
      lines_.push_back({number, std::move(text), {}});
    }
    for (Line& l : lines_) {  // after the vector stopped moving
      const std::string_view s = l.text;
      std::size_t k = 0;
      while (k < s.size()) {
        if (s[k] == ' ' || s[k] == '\t' || s[k] == '\f') {
          ++k;
          continue;
        }
        const std::size_t start = k;
        while (k < s.size() && s[k] != ' ' && s[k] != '\t' && s[k] != '\f') ++k;
        l.tokens.push_back({s.substr(start, k - start), l.number, static_cast<int>(start) + 1});
      }
    }
  }

  [[noreturn]] void fail(int line, int column, const std::string& what) const {
    throw InputError(file_, line, column, what);
  }
  [[noreturn]] void fail(const Token& t, const std::string& what) const {
    fail(t.line, t.column, what + ", got '" + std::string(t.text) + "'");
  }
  int last_line() const { return lines_.empty() ? 1 : lines_.back().number; }

  // The next non-blank line of the header, or nullptr at the end.
  const Line* next_line() {
    if (token_ > 0) ++line_, token_ = 0;  // a section ended on this line
    while (line_ < lines_.size() && lines_[line_].tokens.empty()) ++line_;
    if (line_ == lines_.size()) return nullptr;
    return &lines_[line_++];
  }

  // The next data token of a section, or nothing at a keyword or the end.
  // Sections start on the line after their keyword.
  std::optional<Token> next_token() {
    while (line_ < lines_.size()) {
      const Line& l = lines_[line_];
      if (token_ < l.tokens.size()) {
        const Token& t = l.tokens[token_];
        if (token_ == 0 && is_keyword(t)) return std::nullopt;  // keywords start lines
        ++token_;
        return t;
      }
      ++line_;
      token_ = 0;
    }
    return std::nullopt;
  }
  // After a section's last datum, nothing more may follow on its line.
  void expect_end_of_line(const char* section) {
    if (line_ == lines_.size()) return;
    const Line& l = lines_[line_];
    if (token_ == 0) return;  // the section ended with its last line
    if (token_ < l.tokens.size())
      fail(l.tokens[token_], std::string("expected the end of ") + section);
    ++line_;
    token_ = 0;
  }
  // The keyword that ended a section early, if any.
  std::string stopper() const {
    if (line_ >= lines_.size()) return "the end of the file";
    const Line& l = lines_[line_];
    return token_ < l.tokens.size() ? "'" + std::string(l.tokens[token_].text) + "'"
                                    : "the line's end";
  }
  // Where a short section ran out, for the message.
  std::pair<int, int> here() const {
    if (line_ >= lines_.size()) return {last_line(), 0};
    const Line& l = lines_[line_];
    if (token_ < l.tokens.size()) return {l.number, l.tokens[token_].column};
    return {l.number, 0};
  }

  std::int64_t integer(const Token& t, const char* what) const {
    std::int64_t v = 0;
    const char* b = t.text.data();
    const char* e = b + t.text.size();
    if (b != e && *b == '+') ++b;
    const auto [p, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || p != e) fail(t, std::string("expected ") + what + " (an integer)");
    return v;
  }
  double number(const Token& t, const char* what) const {
    double v = 0;
    const char* b = t.text.data();
    const char* e = b + t.text.size();
    if (b != e && *b == '+') ++b;
    const auto [p, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || p != e || !std::isfinite(v))
      fail(t, std::string("expected ") + what + " (a number)");
    return v;
  }

 private:
  std::string file_;
  std::vector<Line> lines_;
  std::size_t line_ = 0;   // the current line
  std::size_t token_ = 0;  // the next token on it
};

// A header line "KEY : value", "KEY: value" or a bare section keyword.
struct Entry {
  std::string key;
  std::string value;
  int value_column;  // from 1
};

Entry split_entry(const Line& l) {
  const std::string_view s = l.text;
  const std::size_t colon = s.find(':');
  if (colon == std::string_view::npos) return {std::string(trim(s)), "", 0};
  const std::string_view value = trim(s.substr(colon + 1));
  const auto column =
      value.empty() ? colon + 2 : static_cast<std::size_t>(value.data() - s.data()) + 1;
  return {std::string(trim(s.substr(0, colon))), std::string(value), static_cast<int>(column)};
}

int dimension_of(Reader& r, const Line& l, const Entry& e) {
  const Token t{e.value, l.number, e.value_column};
  if (t.text.empty()) r.fail(l.number, e.value_column, "expected a DIMENSION value");
  const std::int64_t n = r.integer(t, "DIMENSION");
  if (n < 1 || n > 1'000'000) r.fail(t, "expected a DIMENSION between 1 and 1000000");
  return static_cast<int>(n);
}

// A city id in 1..n, seen for the first time; returns it from 0.
int city_id(Reader& r, const Token& t, int n, std::vector<bool>& seen) {
  const std::int64_t id = r.integer(t, "a city id");
  if (id < 1 || id > n) r.fail(t, "expected a city id in 1.." + std::to_string(n));
  if (seen[static_cast<std::size_t>(id - 1)])
    r.fail(t, "expected each city id once (this one repeats)");
  seen[static_cast<std::size_t>(id - 1)] = true;
  return static_cast<int>(id - 1);
}

Token need(Reader& r, const char* section, std::size_t got, std::size_t want) {
  if (const auto t = r.next_token()) return *t;
  const auto [line, column] = r.here();
  r.fail(line, column,
         std::string("short ") + section + ": expected " + std::to_string(want) + " numbers, got " +
             std::to_string(got) + " before " + r.stopper());
}

std::vector<Point> read_coordinates(Reader& r, int n, const char* section) {
  std::vector<Point> p(static_cast<std::size_t>(n));
  std::vector<bool> seen(static_cast<std::size_t>(n), false);
  const std::size_t want = 3 * static_cast<std::size_t>(n);
  for (std::size_t k = 0; k < want; k += 3) {
    const int id = city_id(r, need(r, section, k, want), n, seen);
    p[static_cast<std::size_t>(id)].x = r.number(need(r, section, k + 1, want), "a coordinate");
    p[static_cast<std::size_t>(id)].y = r.number(need(r, section, k + 2, want), "a coordinate");
  }
  r.expect_end_of_line(section);
  return p;
}

// Which (i, j) the k-th entry of each EXPLICIT format fills, row by row.
// Column-wise formats of a symmetric matrix equal the opposite row format.
enum class Format { full, upper_row, lower_row, upper_diag_row, lower_diag_row };

std::optional<Format> format_of(const std::string& s) {
  if (s == "FULL_MATRIX") return Format::full;
  if (s == "UPPER_ROW" || s == "LOWER_COL") return Format::upper_row;
  if (s == "LOWER_ROW" || s == "UPPER_COL") return Format::lower_row;
  if (s == "UPPER_DIAG_ROW" || s == "LOWER_DIAG_COL") return Format::upper_diag_row;
  if (s == "LOWER_DIAG_ROW" || s == "UPPER_DIAG_COL") return Format::lower_diag_row;
  return std::nullopt;
}

std::vector<std::int64_t> read_weights(Reader& r, int n, Format f) {
  const auto un = static_cast<std::size_t>(n);
  std::vector<std::int64_t> w(un * un, 0);
  std::vector<std::pair<int, int>> cells;
  for (int i = 0; i < n; ++i) {
    int lo = 0, hi = n;  // columns j in [lo, hi) of row i
    switch (f) {
      case Format::full:
        break;
      case Format::upper_row:
        lo = i + 1;
        break;
      case Format::lower_row:
        hi = i;
        break;
      case Format::upper_diag_row:
        lo = i;
        break;
      case Format::lower_diag_row:
        hi = i + 1;
        break;
    }
    for (int j = lo; j < hi; ++j) cells.emplace_back(i, j);
  }
  std::vector<Token> where(f == Format::full ? un * un : 0, Token{{}, 0, 0});
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const Token t = need(r, "EDGE_WEIGHT_SECTION", k, cells.size());
    const std::int64_t v = r.integer(t, "an edge weight");
    if (v < 0) r.fail(t, "expected a non-negative edge weight");
    const auto [i, j] = cells[k];
    if (i == j) continue;
    const std::size_t ij = static_cast<std::size_t>(i) * un + static_cast<std::size_t>(j);
    const std::size_t ji = static_cast<std::size_t>(j) * un + static_cast<std::size_t>(i);
    if (f == Format::full) {
      w[ij] = v;
      where[ij] = t;
      if (j < i && w[ji] != v)
        r.fail(t, "expected a symmetric FULL_MATRIX (entry " + std::to_string(j + 1) + "," +
                      std::to_string(i + 1) + " is " + std::to_string(w[ji]) + ")");
    } else {
      w[ij] = w[ji] = v;
    }
  }
  r.expect_end_of_line("EDGE_WEIGHT_SECTION");
  return w;
}

std::optional<TsplibInstance::Type> type_of(const std::string& s) {
  using T = TsplibInstance::Type;
  if (s == "EUC_2D") return T::euc_2d;
  if (s == "CEIL_2D") return T::ceil_2d;
  if (s == "ATT") return T::att;
  if (s == "GEO") return T::geo;
  if (s == "MAN_2D") return T::man_2d;
  if (s == "MAX_2D") return T::max_2d;
  if (s == "EXPLICIT") return T::explicit_matrix;
  return std::nullopt;
}

// The TSPLIB95 distance functions (see the header and the data README).
std::int64_t nint(double x) { return static_cast<std::int64_t>(x + 0.5); }

double geo_radians(double x) {
  constexpr double pi = 3.141592;
  const double deg = static_cast<double>(static_cast<std::int64_t>(x));  // truncate
  const double min = x - deg;
  return pi * (deg + 5.0 * min / 3.0) / 180.0;
}

}  // namespace

std::int64_t TsplibInstance::distance(int i, int j) const {
  if (i == j) return 0;
  const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
  if (type_ == Type::explicit_matrix) return weights_[ui * static_cast<std::size_t>(n_) + uj];
  const Point a = coords_[ui], b = coords_[uj];
  const double dx = a.x - b.x, dy = a.y - b.y;
  switch (type_) {
    case Type::euc_2d:
      return nint(std::sqrt(dx * dx + dy * dy));
    case Type::ceil_2d:
      return static_cast<std::int64_t>(std::ceil(std::sqrt(dx * dx + dy * dy)));
    case Type::att: {
      const double r = std::sqrt((dx * dx + dy * dy) / 10.0);
      const std::int64_t t = nint(r);
      return static_cast<double>(t) < r ? t + 1 : t;
    }
    case Type::geo: {
      constexpr double rrr = 6378.388;
      const double lat_i = geo_radians(a.x), lon_i = geo_radians(a.y);
      const double lat_j = geo_radians(b.x), lon_j = geo_radians(b.y);
      const double q1 = std::cos(lon_i - lon_j);
      const double q2 = std::cos(lat_i - lat_j);
      const double q3 = std::cos(lat_i + lat_j);
      const double c = std::clamp(0.5 * ((1.0 + q1) * q2 - (1.0 - q1) * q3), -1.0, 1.0);
      return static_cast<std::int64_t>(rrr * std::acos(c) + 1.0);
    }
    case Type::man_2d:
      return nint(std::abs(dx) + std::abs(dy));
    case Type::max_2d:
      return std::max(nint(std::abs(dx)), nint(std::abs(dy)));
    case Type::explicit_matrix:
      break;
  }
  return 0;
}

DistanceMatrix TsplibInstance::matrix() const {
  DistanceMatrix m(n_);
  for (int i = 0; i < n_; ++i)
    for (int j = i + 1; j < n_; ++j) {
      const auto v = static_cast<double>(distance(i, j));
      m.set(i, j, v);
      m.set(j, i, v);
    }
  return m;
}

TsplibInstance parse_tsplib(std::istream& in, const std::string& file) {
  Reader r(in, file);
  TsplibInstance inst;
  std::optional<int> n;
  std::optional<TsplibInstance::Type> type;
  std::optional<Format> format;
  bool have_coords = false, have_weights = false;
  const auto need_dimension = [&](const Line& l, const std::string& key) {
    if (!n) r.fail(l.number, 1, "expected DIMENSION before " + key);
    return *n;
  };
  while (const Line* l = r.next_line()) {
    const Entry e = split_entry(*l);
    const auto bad_value = [&](const std::string& expected) {
      r.fail(l->number, e.value_column, "expected " + expected + ", got '" + e.value + "'");
    };
    if (e.key == "EOF") break;
    if (e.key == "NAME") {
      inst.name_ = e.value;
    } else if (e.key == "COMMENT" || e.key == "DISPLAY_DATA_TYPE" || e.key == "NODE_COORD_TYPE") {
      // descriptive only
    } else if (e.key == "TYPE") {
      if (e.value != "TSP") bad_value("TYPE TSP (symmetric)");
    } else if (e.key == "DIMENSION") {
      n = dimension_of(r, *l, e);
    } else if (e.key == "EDGE_WEIGHT_TYPE") {
      type = type_of(e.value);
      if (!type)
        bad_value("an EDGE_WEIGHT_TYPE of EUC_2D, CEIL_2D, ATT, GEO, MAN_2D, MAX_2D, EXPLICIT");
    } else if (e.key == "EDGE_WEIGHT_FORMAT") {
      format = format_of(e.value);
      if (!format && e.value != "FUNCTION")
        bad_value(
            "an EDGE_WEIGHT_FORMAT of FULL_MATRIX, UPPER_ROW, LOWER_ROW, UPPER_DIAG_ROW, "
            "LOWER_DIAG_ROW (or a *_COL twin)");
    } else if (e.key == "NODE_COORD_SECTION") {
      inst.coords_ = read_coordinates(r, need_dimension(*l, e.key), "NODE_COORD_SECTION");
      have_coords = true;
    } else if (e.key == "DISPLAY_DATA_SECTION") {
      read_coordinates(r, need_dimension(*l, e.key), "DISPLAY_DATA_SECTION");  // drawing only
    } else if (e.key == "EDGE_WEIGHT_SECTION") {
      const int dim = need_dimension(*l, e.key);
      if (!format) r.fail(l->number, 1, "expected EDGE_WEIGHT_FORMAT before EDGE_WEIGHT_SECTION");
      inst.weights_ = read_weights(r, dim, *format);
      have_weights = true;
    } else {
      r.fail(l->number, 1, "expected a TSPLIB keyword, got '" + e.key + "'");
    }
  }
  const int end = r.last_line();
  if (!n) r.fail(end, 0, "expected a DIMENSION");
  if (!type) r.fail(end, 0, "expected an EDGE_WEIGHT_TYPE");
  if (*type == TsplibInstance::Type::explicit_matrix ? !have_weights : !have_coords)
    r.fail(end, 0,
           *type == TsplibInstance::Type::explicit_matrix
               ? "expected an EDGE_WEIGHT_SECTION for EDGE_WEIGHT_TYPE EXPLICIT"
               : "expected a NODE_COORD_SECTION");
  inst.n_ = *n;
  inst.type_ = *type;
  return inst;
}

Tour parse_tsplib_tour(std::istream& in, const std::string& file, int dimension) {
  Reader r(in, file);
  std::optional<int> n;
  std::optional<Tour> tour;
  while (const Line* l = r.next_line()) {
    const Entry e = split_entry(*l);
    if (e.key == "EOF") break;
    if (e.key == "NAME" || e.key == "COMMENT") continue;
    if (e.key == "TYPE") {
      if (e.value != "TOUR")
        r.fail(l->number, e.value_column, "expected TYPE TOUR, got '" + e.value + "'");
    } else if (e.key == "DIMENSION") {
      n = dimension_of(r, *l, e);
      if (dimension >= 0 && *n != dimension)
        r.fail(l->number, e.value_column,
               "expected DIMENSION " + std::to_string(dimension) + " (the instance's), got " +
                   std::to_string(*n));
    } else if (e.key == "TOUR_SECTION") {
      // rd100.opt.tour has no DIMENSION: then the ids must be 1..k, k of them.
      if (!n && dimension >= 0) n = dimension;
      const int limit = n ? *n : 1'000'000;
      std::vector<bool> seen(static_cast<std::size_t>(limit), false);
      std::vector<Token> ids;
      tour.emplace();
      for (;;) {
        const std::optional<Token> t = r.next_token();
        if (t && t->text == "-1") break;
        if (!t) {
          const auto [line, column] = r.here();
          r.fail(line, column,
                 "short TOUR_SECTION: expected " + (n ? std::to_string(*n) : std::string("the")) +
                     " city ids and -1, got " + std::to_string(tour->size()) + " before " +
                     r.stopper());
        }
        tour->push_back(city_id(r, *t, limit, seen));
        ids.push_back(*t);
      }
      if (!n)
        for (std::size_t k = 0; k < ids.size(); ++k)
          if ((*tour)[k] >= static_cast<int>(ids.size()))
            r.fail(ids[k], "expected a city id in 1.." + std::to_string(ids.size()) +
                               " (the tour's length)");
      if (n && static_cast<int>(tour->size()) != *n) {
        const auto [line, column] = r.here();
        r.fail(line, column,
               "expected " + std::to_string(*n) + " city ids before -1, got " +
                   std::to_string(tour->size()));
      }
      r.expect_end_of_line("TOUR_SECTION");
    } else {
      r.fail(l->number, 1, "expected a TSPLIB tour keyword, got '" + e.key + "'");
    }
  }
  if (!tour) r.fail(r.last_line(), 0, "expected a TOUR_SECTION");
  return *tour;
}

TsplibInstance read_tsplib(const std::string& path) {
  std::istringstream in(read_text_file(path, "TSPLIB file", kMaxTsplibBytes));
  return parse_tsplib(in, path);
}

Tour read_tsplib_tour(const std::string& path, int dimension) {
  std::istringstream in(read_text_file(path, "TSPLIB tour file", kMaxTsplibBytes));
  return parse_tsplib_tour(in, path, dimension);
}

namespace {

// TSPLIB95's `solutions` (tests/data/tsplib/solutions), less dsj1000, whose
// listed value holds for CEIL_2D only.
constexpr std::pair<std::string_view, std::int64_t> kPublishedOptima[] = {
    {"a280", 2579},         {"ali535", 202339},      {"att48", 10628},    {"att532", 27686},
    {"bayg29", 1610},       {"bays29", 2020},        {"berlin52", 7542},  {"bier127", 118282},
    {"brazil58", 25395},    {"brd14051", 469385},    {"brg180", 1950},    {"burma14", 3323},
    {"ch130", 6110},        {"ch150", 6528},         {"d198", 15780},     {"d493", 35002},
    {"d657", 48912},        {"d1291", 50801},        {"d1655", 62128},    {"d2103", 80450},
    {"d15112", 1573084},    {"d18512", 645238},      {"dantzig42", 699},  {"eil51", 426},
    {"eil76", 538},         {"eil101", 629},         {"fl417", 11861},    {"fl1400", 20127},
    {"fl1577", 22249},      {"fl3795", 28772},       {"fnl4461", 182566}, {"fri26", 937},
    {"gil262", 2378},       {"gr17", 2085},          {"gr21", 2707},      {"gr24", 1272},
    {"gr48", 5046},         {"gr96", 55209},         {"gr120", 6942},     {"gr137", 69853},
    {"gr202", 40160},       {"gr229", 134602},       {"gr431", 171414},   {"gr666", 294358},
    {"hk48", 11461},        {"kroA100", 21282},      {"kroB100", 22141},  {"kroC100", 20749},
    {"kroD100", 21294},     {"kroE100", 22068},      {"kroA150", 26524},  {"kroB150", 26130},
    {"kroA200", 29368},     {"kroB200", 29437},      {"lin105", 14379},   {"lin318", 42029},
    {"linhp318", 41345},    {"nrw1379", 56638},      {"p654", 34643},     {"pa561", 2763},
    {"pcb442", 50778},      {"pcb1173", 56892},      {"pcb3038", 137694}, {"pla7397", 23260728},
    {"pla33810", 66048945}, {"pla85900", 142382641}, {"pr76", 108159},    {"pr107", 44303},
    {"pr124", 59030},       {"pr136", 96772},        {"pr144", 58537},    {"pr152", 73682},
    {"pr226", 80369},       {"pr264", 49135},        {"pr299", 48191},    {"pr439", 107217},
    {"pr1002", 259045},     {"pr2392", 378032},      {"rat99", 1211},     {"rat195", 2323},
    {"rat575", 6773},       {"rat783", 8806},        {"rd100", 7910},     {"rd400", 15281},
    {"rl1304", 252948},     {"rl1323", 270199},      {"rl1889", 316536},  {"rl5915", 565530},
    {"rl5934", 556045},     {"rl11849", 923288},     {"si175", 21407},    {"si535", 48450},
    {"si1032", 92650},      {"st70", 675},           {"swiss42", 1273},   {"ts225", 126643},
    {"tsp225", 3916},       {"u159", 42080},         {"u574", 36905},     {"u724", 41910},
    {"u1060", 224094},      {"u1432", 152970},       {"u1817", 57201},    {"u2152", 64253},
    {"u2319", 234256},      {"ulysses16", 6859},     {"ulysses22", 7013}, {"usa13509", 19982859},
    {"vm1084", 239297},     {"vm1748", 336556},
};

}  // namespace

std::optional<std::int64_t> published_optimum(const TsplibInstance& instance) {
  const std::string_view name = instance.name();
  std::size_t digits = name.size();
  while (digits > 0 && name[digits - 1] >= '0' && name[digits - 1] <= '9') --digits;
  if (name.substr(digits) != std::to_string(instance.size())) return std::nullopt;
  for (const auto& [known, length] : kPublishedOptima)
    if (known == name) return length;
  return std::nullopt;
}

}  // namespace courier
