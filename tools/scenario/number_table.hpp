// Tables of numbers lifted out of a YAML text before yaml-cpp parses it.
//
// Why: a profile file's leg tables (`spread.legs`, `spread.distances`) hold
// some 40,000 numbers, and yaml-cpp spends ~0.1 s on them (its scanner, a
// node per number, a stream per conversion): nine tenths of a small run.
// `courier calibrate` writes every row of such a table as one flow list on a
// line of its own, so rows in exactly that form are read here with
// std::from_chars instead, and their lines blanked in the text (the other
// lines keep their numbers, for messages). A table in any other form (a
// comment or a blank line among its rows, a number yaml-cpp would read
// differently) is left whole in the text, so a file written by hand reads as
// before. Readers that find a lifted table wrong re-read the original text
// through yaml-cpp to report it at its line (tools/scenario/profile_yaml.cpp).
#pragma once

#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace courier {

struct NumberRow {
  std::vector<double> values;
  // Which values were written as integers ("12", "-3", "0"; not "12.0",
  // "1e3" or "012"): what yaml-cpp would read as one.
  std::vector<bool> integer;
};

struct NumberTable {
  // depth 2: a list of lists of numbers, one row per group ("    - [1, 2]");
  // depth 3: a list of lists of lists ("    - - [1, 2]" opens a group,
  // "      - [3, 4]" continues it).
  int depth = 0;
  std::vector<std::vector<NumberRow>> groups;  // [group][row]
};

// Lifts the tables named by `keys`, each "SECTION.KEY": a top-level key
// SECTION (at column 0) holding KEY at an indent of two, whose value is a
// table in calibrate's form at an indent of four. Returns the lifted ones by
// name, and blanks their rows in `text`, which then holds KEY with no value.
std::map<std::string, NumberTable> lift_number_tables(std::string& text,
                                                      std::initializer_list<std::string_view> keys);

}  // namespace courier
