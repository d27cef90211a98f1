// The leg tables a profile file holds are read without yaml-cpp when they are
// in calibrate's form (tools/scenario/number_table.hpp): the numbers read
// that way must be exactly yaml-cpp's, a table in any other form must be left
// to yaml-cpp, and a wrong table must be reported as yaml-cpp reports it.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "sim/input_error.hpp"
#include "tools/scenario/default_profile.hpp"
#include "tools/scenario/number_table.hpp"
#include "tools/scenario/profile_yaml.hpp"

namespace {

using namespace courier;

// The same document with its tables' keys commented ("legs: # ..."), which
// keeps them out of lift_number_tables: what yaml-cpp alone makes of it, at
// the same line numbers.
std::string unliftable(std::string text) {
  for (const std::string key : {"  legs:\n", "  distances:\n", "  spanning_tree_residuals:\n"}) {
    const std::string slow = key.substr(0, key.size() - 1) + " # read by yaml-cpp\n";
    for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at))
      text.replace(at, key.size(), slow);
  }
  return text;
}

void check_same(const std::optional<LegSpread>& a, const std::optional<LegSpread>& b) {
  REQUIRE(a.has_value() == b.has_value());
  if (!a) return;
  CHECK(a->class_bounds == b->class_bounds);
  CHECK(a->budgets == b->budgets);
  REQUIRE(a->legs.size() == b->legs.size());
  std::size_t legs = 0;
  for (std::size_t c = 0; c < a->legs.size(); ++c) {
    REQUIRE(a->legs[c].size() == b->legs[c].size());
    for (std::size_t k = 0; k < a->legs[c].size(); ++k, ++legs) {
      CHECK(a->legs[c][k].complete == b->legs[c][k].complete);  // bit for bit, not approximately
      CHECK(a->legs[c][k].travel == b->legs[c][k].travel);
      CHECK(a->legs[c][k].distance == b->legs[c][k].distance);
    }
  }
  CHECK(legs > 100);
}

std::string error_of(const std::string& text) {
  try {
    parse_profile_file(text, "p.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* const kTables = R"(spread:
  legs:
    - - [2, 0.5, 1e-05]
      - [1.5, 0.25, 3]
    - - [4, 1, 2]
  distances:
    - [1, 2]
    - [33]
other: 1
)";

}  // namespace

TEST_CASE("calibrate's tables are lifted exactly, their lines blanked") {
  std::string text = kTables;
  const auto tables = lift_number_tables(text, {"spread.legs", "spread.distances"});
  REQUIRE(tables.size() == 2);
  // The values of each group's rows, and which were written as integers.
  auto values = [](const NumberTable& t) {
    std::vector<std::vector<std::vector<double>>> v;
    for (const auto& group : t.groups) {
      v.emplace_back();
      for (const NumberRow& row : group) v.back().push_back(row.values);
    }
    return v;
  };
  const NumberTable& legs = tables.at("spread.legs");
  CHECK(legs.depth == 3);
  CHECK(values(legs) == std::vector<std::vector<std::vector<double>>>{
                            {{2, 0.5, 1e-05}, {1.5, 0.25, 3}}, {{4, 1, 2}}});
  CHECK(legs.groups[0][0].integer == std::vector<bool>{true, false, false});
  CHECK(legs.groups[0][1].integer == std::vector<bool>{false, false, true});
  const NumberTable& d = tables.at("spread.distances");
  CHECK(d.depth == 2);
  CHECK(values(d) == std::vector<std::vector<std::vector<double>>>{{{1, 2}}, {{33}}});
  CHECK(text == "spread:\n  legs:\n\n\n\n  distances:\n\n\nother: 1\n");
}

TEST_CASE("a table in any other form stays for yaml-cpp") {
  const std::vector<std::string> others = {
      "spread:\n  legs:\n    - - [1, 2]\n    # a comment among the rows\n      - [3, 4]\n",
      "spread:\n  legs:\n    - - [1, 2]\n\n      - [3, 4]\n",
      "spread:\n  legs:\n    - - [1, inf]\n",
      "spread:\n  legs:\n    - - [1, .inf]\n",
      "spread:\n  legs:\n    - - [+1, 2]\n",
      "spread:\n  legs:\n    - - [0x10, 2]\n",
      "spread:\n  legs:\n    - - [1_000, 2]\n",
      "spread:\n  legs:\n    - - [1, 2]  # trailing comment\n",
      "spread:\n  legs:\n    - - [1, 2, ]\n",
      "spread:\n  legs:\n    - - [1, 2]\n    - [3, 4]\n",                 // depths mixed
      "spread:\n  legs:\n    - - [1, 2]\n    other: 3\n",                 // more of the value
      "spread:\n  legs:\n    - - [1, 2]\n# a comment\n      - [3, 4]\n",  // continues after it
      "spread:\n  legs: &a\n    - - [1, 2]\n",
      "spreads:\n  legs:\n    - - [1, 2]\n",
      "spread: {legs: [[[1, 2]]]}\n",
  };
  for (const std::string& original : others) {
    CAPTURE(original);
    std::string text = original;
    CHECK(lift_number_tables(text, {"spread.legs"}).empty());
    CHECK(text == original);
  }
}

TEST_CASE("the built-in profile reads the same with and without lifting") {
  const std::string text(default_profile_text());
  const ProfileFile fast = parse_profile_file(text, "standard.yaml");
  const ProfileFile slow = parse_profile_file(unliftable(text), "standard.yaml");
  check_same(fast.spread, slow.spread);
  check_same(fast.improved_spread, slow.improved_spread);
  CHECK(fast.tree_residuals == slow.tree_residuals);
  CHECK(fast.profile.breakpoints().size() == slow.profile.breakpoints().size());
}

TEST_CASE("a wrong lifted table is reported as yaml-cpp reports it") {
  const std::string text(default_profile_text());
  // Each keeps the tables in calibrate's form, so they are lifted.
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const std::size_t at = t.find(from);
    REQUIRE(at != std::string::npos);
    t.replace(at, from.size(), to);
    return t;
  };
  const std::size_t row = text.find("    - - [", text.find("\nspread:")) + 9;
  const std::string first = text.substr(row, text.find(',', row) - row);  // its first number
  const std::vector<std::string> wrong = {
      replaced("    - - [" + first + ",", "    - - [1e13,"),  // out of range
      replaced("    - - [" + first + ",", "    - - [1, 2]\n      - [" + first + ","),  // too short
      replaced("  distances:\n    - [", "  distances:\n    - [0, "),  // a distance 0, one too many
      replaced("  spanning_tree_residuals:\n    - [4,", "  spanning_tree_residuals:\n    - [4.0,"),
  };
  for (const std::string& t : wrong) {
    std::string lifted = t;
    CHECK(lift_number_tables(
              lifted, {"spread.legs", "spread.distances", "tour_model.spanning_tree_residuals"})
              .size() == 3);
    const std::string fast = error_of(t);
    CHECK_FALSE(fast.empty());
    CHECK(fast == error_of(unliftable(t)));
    CHECK(fast.find("p.yaml:") == 0);  // located
  }
  // "04" is not an integer to the lifted reader, so yaml-cpp reads the file
  // (as 4).
  const std::string leading_zero =
      replaced("  spanning_tree_residuals:\n    - [4,", "  spanning_tree_residuals:\n    - [04,");
  CHECK(parse_profile_file(leading_zero, "p.yaml").tree_residuals ==
        parse_profile_file(text, "p.yaml").tree_residuals);
}
