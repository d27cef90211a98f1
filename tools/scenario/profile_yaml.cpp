#include "tools/scenario/profile_yaml.hpp"

#include "tools/scenario/number_table.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace courier {
namespace {

// Runs a validating constructor; its std::invalid_argument becomes an
// InputError located at `node`.
template <class F>
auto located(const YamlReader& node, F&& make) {
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    node.fail(e.what());
  }
}

// A lifted table (number_table.hpp) that is not what its key needs. It is
// never shown: parse_profile_file then reads the whole text through yaml-cpp,
// which reports the problem at its line.
struct LiftedTableError {};

// `spread` (leg_spread.hpp): class_bounds, budgets, legs[class] of
// [complete, travel at each budget], and (optional) distances[class], each
// leg's d. `lifted_legs`, `lifted_distances`: those tables when they were
// lifted out of the text (then their nodes are empty), else null.
LegSpread read_leg_spread(const YamlReader& node, const NumberTable* lifted_legs,
                          const NumberTable* lifted_distances) {
  node.allow_only({"class_bounds", "budgets", "legs", "distances"});
  auto numbers = [](const YamlReader& list) {
    list.expect_sequence();
    std::vector<double> v;
    for (std::size_t i = 0; i < list.size(); ++i) v.push_back(list.at(i).as_double(0, 1e12));
    return v;
  };
  LegSpread spread;
  spread.class_bounds = numbers(node["class_bounds"]);
  spread.budgets = numbers(node["budgets"]);
  if (spread.budgets.empty()) node["budgets"].fail("expected at least one budget");
  auto in_range = [](const NumberRow& row) {
    for (double x : row.values)
      if (x < 0 || x > 1e12) throw LiftedTableError{};
  };
  if (lifted_legs) {
    if (lifted_legs->depth != 3 || lifted_legs->groups.size() != spread.class_bounds.size() + 1)
      throw LiftedTableError{};
    for (const auto& rows : lifted_legs->groups) {
      if (rows.empty()) throw LiftedTableError{};
      std::vector<LegSpread::Leg> cls;
      for (const NumberRow& row : rows) {
        in_range(row);
        const std::vector<double>& v = row.values;
        if (v.size() != 1 + spread.budgets.size()) throw LiftedTableError{};
        cls.push_back({v.front(), {v.begin() + 1, v.end()}});
      }
      spread.legs.push_back(std::move(cls));
    }
  }
  if (lifted_legs && lifted_distances) {
    if (lifted_distances->depth != 2 || lifted_distances->groups.size() != spread.legs.size())
      throw LiftedTableError{};
    for (std::size_t c = 0; c < spread.legs.size(); ++c) {
      const NumberRow& row = lifted_distances->groups[c].front();
      in_range(row);
      const std::vector<double>& d = row.values;
      if (d.size() != spread.legs[c].size()) throw LiftedTableError{};
      for (std::size_t k = 0; k < d.size(); ++k) {
        if (!(d[k] > 0)) throw LiftedTableError{};
        spread.legs[c][k].distance = d[k];
      }
    }
    return spread;
  }
  if (lifted_legs && !node.has("distances")) return spread;
  // One table lifted and the other not: read both from the text.
  if (lifted_legs || lifted_distances) throw LiftedTableError{};
  const YamlReader classes = node["legs"];
  classes.expect_sequence();
  if (classes.size() != spread.class_bounds.size() + 1)
    classes.fail("expected one list of legs per class of d (class_bounds + 1)");
  for (std::size_t c = 0; c < classes.size(); ++c) {
    const YamlReader rows = classes.at(c);
    rows.expect_sequence();
    if (rows.size() == 0) rows.fail("expected at least one leg");
    std::vector<LegSpread::Leg> legs;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const std::vector<double> row = numbers(rows.at(k));
      if (row.size() != 1 + spread.budgets.size())
        rows.at(k).fail("expected [complete, travel at each budget]");
      legs.push_back({row.front(), {row.begin() + 1, row.end()}});
    }
    spread.legs.push_back(std::move(legs));
  }
  if (!node.has("distances")) return spread;
  const YamlReader distances = node["distances"];
  distances.expect_sequence();
  if (distances.size() != spread.legs.size())
    distances.fail("expected one list of distances per class of d (as legs)");
  for (std::size_t c = 0; c < distances.size(); ++c) {
    const std::vector<double> d = numbers(distances.at(c));
    if (d.size() != spread.legs[c].size())
      distances.at(c).fail("expected one distance per leg of the class (" +
                           std::to_string(spread.legs[c].size()) + ")");
    for (std::size_t k = 0; k < d.size(); ++k) {
      if (!(d[k] > 0)) distances.at(c).at(k).fail("expected a distance > 0");
      spread.legs[c][k].distance = d[k];
    }
  }
  return spread;
}

// `profile_classes` (profile_classes.hpp): bounds, and one profile per class.
ProfileClasses read_profile_classes(const YamlReader& node) {
  node.allow_only({"bounds", "profiles"});
  const YamlReader bounds = node["bounds"];
  bounds.expect_sequence();
  ProfileClasses classes;
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    classes.bounds.push_back(bounds.at(i).as_double(0, 1e12));
    if (i > 0 && !(classes.bounds[i] > classes.bounds[i - 1]))
      bounds.at(i).fail("expected increasing bounds");
  }
  const YamlReader profiles = node["profiles"];
  profiles.expect_sequence();
  if (profiles.size() != classes.bounds.size() + 1)
    profiles.fail("expected one profile per class of d (bounds + 1)");
  for (std::size_t c = 0; c < profiles.size(); ++c)
    classes.profiles.push_back(read_path_profile(profiles.at(c)));
  return classes;
}

}  // namespace

scheduling::PathProfile read_path_profile(const YamlReader& node) {
  if (node.is_map() && node.has("file")) {
    node.allow_only({"file"});
    std::filesystem::path file = node["file"].as_string();
    if (file.is_relative()) file = std::filesystem::path(node.file()).parent_path() / file;
    return load_profile_file(file.lexically_normal().string()).profile;
  }
  if (node.is_map() && node.has("breakpoints")) {
    node.allow_only({"breakpoints", "complete_at"});
    const YamlReader list = node["breakpoints"];
    list.expect_sequence();
    if (list.size() == 0) list.fail("expected at least one breakpoint [x, y]");
    std::vector<scheduling::Breakpoint> points;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YamlReader p = list.at(i);
      p.expect_sequence();
      if (p.size() != 2) p.fail("expected a breakpoint [x, y]");
      points.push_back({p.at(0).as_double(), p.at(1).as_double()});
    }
    scheduling::PathProfile profile =
        located(list, [&] { return scheduling::PathProfile::piecewise(points); });
    if (!node.has("complete_at")) return profile;
    const YamlReader complete = node["complete_at"];
    const double x = complete.as_double();
    return located(complete, [&] { return profile.with_complete_at(x); });
  }
  node.expect_map();
  node.allow_only({"speed", "a", "b", "tau_pt"});
  const double speed = node.has("speed") ? node["speed"].as_double() : 1.0;
  const double a = node["a"].as_double();
  const double b = node["b"].as_double();
  const double tau_pt = node["tau_pt"].as_double();
  return located(node, [&] { return scheduling::PathProfile::paper(a, b, tau_pt, speed); });
}

scheduling::TourProfile read_tour_profile(const YamlReader& node) {
  node.allow_only({"optimal_length", "lambda", "exchange_time"});
  const double optimal = node["optimal_length"].as_double();
  const double exchange = node["exchange_time"].as_double();
  const YamlReader lambda = node["lambda"];
  if (lambda.is_scalar())
    return located(node,
                   [&] { return scheduling::TourProfile(optimal, lambda.as_double(), exchange); });
  lambda.expect_sequence();
  std::vector<scheduling::LambdaPoint> table;
  for (std::size_t i = 0; i < lambda.size(); ++i) {
    const YamlReader p = lambda.at(i);
    p.expect_sequence();
    if (p.size() != 2) p.fail("expected a table entry [n, lambda]");
    table.push_back({static_cast<std::size_t>(p.at(0).as_int(1, 1000000)), p.at(1).as_double()});
  }
  return located(lambda, [&] { return scheduling::TourProfile(optimal, table, exchange); });
}

namespace {

// The profile file at `root`; `tables`: its leg tables lifted out of the text.
ProfileFile read_profile_file(const YamlReader& root,
                              const std::map<std::string, NumberTable>& tables,
                              const std::string& name) {
  auto lifted = [&tables](const std::string& key) -> const NumberTable* {
    const auto it = tables.find(key);
    return it == tables.end() ? nullptr : &it->second;
  };
  root.allow_only({"profile", "improved_profile", "profile_classes", "improved_profile_classes",
                   "tour_profile", "tour_model", "spread", "improved_spread", "calibration"});
  ProfileFile file{read_path_profile(root["profile"]),
                   std::nullopt,
                   std::nullopt,
                   std::nullopt,
                   {},
                   {},
                   {},
                   {},
                   std::nullopt,
                   std::nullopt,
                   std::nullopt,
                   std::nullopt,
                   std::nullopt,
                   std::nullopt,
                   {},
                   name};
  if (lifted("tour_model.spanning_tree_residuals") && !root.has("tour_model"))
    throw LiftedTableError{};
  if (root.has("tour_model")) {
    const YamlReader model = root["tour_model"];
    model.allow_only({"kappa", "lambda", "spanning_tree_ratio", "spanning_tree_residuals"});
    if (const NumberTable* rows = lifted("tour_model.spanning_tree_residuals")) {
      if (!model.has("spanning_tree_residuals") || rows->depth != 2) throw LiftedTableError{};
      for (const std::vector<NumberRow>& group : rows->groups) {
        const NumberRow& row = group.front();
        const std::vector<double>& v = row.values;
        if (v.size() < 3 || !row.integer[0] || v[0] < 1 || v[0] > 1000000) throw LiftedTableError{};
        for (std::size_t j = 1; j < v.size(); ++j)
          if (v[j] < 1e-6 || v[j] > 1e6 || (j > 1 && v[j] < v[j - 1])) throw LiftedTableError{};
        file.tree_residuals.emplace_back(static_cast<int>(v[0]),
                                         std::vector<double>(v.begin() + 1, v.end()));
      }
    } else if (model.has("spanning_tree_residuals")) {
      const YamlReader table = model["spanning_tree_residuals"];
      table.expect_sequence();
      for (std::size_t i = 0; i < table.size(); ++i) {
        const YamlReader row = table.at(i);
        row.expect_sequence();
        if (row.size() < 3) row.fail("expected [n, quantiles of the residual (at least two)]");
        const int n = static_cast<int>(row.at(0).as_int(1, 1000000));
        std::vector<double> q;
        for (std::size_t j = 1; j < row.size(); ++j) {
          q.push_back(row.at(j).as_double(1e-6, 1e6));
          if (q.size() > 1 && q.back() < q[q.size() - 2])
            row.at(j).fail("expected quantiles in increasing order");
        }
        file.tree_residuals.emplace_back(n, std::move(q));
      }
    }
    for (const char* key : {"kappa", "lambda", "spanning_tree_ratio"}) {
      if (!model.has(key) && std::string(key) == "spanning_tree_ratio") continue;  // optional
      const YamlReader table = model[key];
      table.expect_sequence();
      for (std::size_t i = 0; i < table.size(); ++i) {
        const YamlReader row = table.at(i);
        row.expect_sequence();
        if (row.size() != 2) row.fail("expected [n, value]");
        const int n = static_cast<int>(row.at(0).as_int(1, 1000000));
        const double value = row.at(1).as_double(1e-12, 1e12);
        if (std::string(key) == "kappa")
          file.kappa.emplace_back(n, value);
        else if (std::string(key) == "spanning_tree_ratio")
          file.tree_ratio.emplace_back(n, value);
        else
          file.lambda.push_back({static_cast<std::size_t>(n), value});
      }
    }
  }
  if (root.has("improved_profile"))
    file.improved_profile = read_path_profile(root["improved_profile"]);
  if (root.has("profile_classes")) file.classes = read_profile_classes(root["profile_classes"]);
  if (root.has("improved_profile_classes"))
    file.improved_classes = read_profile_classes(root["improved_profile_classes"]);
  if (root.has("tour_profile")) file.tour_profile = read_tour_profile(root["tour_profile"]);
  if (root.has("calibration")) {
    const YamlReader calibration = root["calibration"];
    calibration.expect_map();  // free-form record of how it was measured
    if (calibration.has("expansion_cost"))
      file.expansion_cost = calibration["expansion_cost"].as_double(1e-12, 1e12);
    if (calibration.has("speed")) file.speed = calibration["speed"].as_double(1e-12, 1e12);
    if (calibration.has("paper_form"))
      file.paper_form = read_path_profile(calibration["paper_form"]);
    if (calibration.has("world")) {
      const YamlReader world = calibration["world"];
      world.expect_map();
      if (world.has("width"))
        file.domain.width = static_cast<int>(world["width"].as_int(1, 1 << 20));
      if (world.has("height"))
        file.domain.height = static_cast<int>(world["height"].as_int(1, 1 << 20));
      if (world.has("obstacle_density"))
        file.domain.density = world["obstacle_density"].as_double(0, 1);
      if (world.has("map_hash")) file.domain.map_hash = world["map_hash"].as_string();
    }
    if (calibration.has("distance")) {
      const YamlReader d = calibration["distance"];
      file.domain.min_distance = d["min"].as_double(0, 1e12);
      file.domain.max_distance = d["max"].as_double(0, 1e12);
    }
    if (calibration.has("motion")) {
      const YamlReader m = calibration["motion"];
      if (m.has("unplanned_speed_factor"))
        file.domain.unplanned_speed_factor = m["unplanned_speed_factor"].as_double(0, 1);
      if (m.has("wall_following_speed_factor"))
        file.domain.wall_following_speed_factor = m["wall_following_speed_factor"].as_double(0, 1);
    }
  }
  for (const std::string key : {"spread", "improved_spread"}) {
    if (!root.has(key)) {
      if (lifted(key + ".legs") || lifted(key + ".distances")) throw LiftedTableError{};
      continue;
    }
    (key == "spread" ? file.spread : file.improved_spread) =
        read_leg_spread(root[key], lifted(key + ".legs"), lifted(key + ".distances"));
  }
  return file;
}

}  // namespace

ProfileFile parse_profile_file(const std::string& text, const std::string& name) {
  std::string rest = text;
  const std::map<std::string, NumberTable> tables =
      lift_number_tables(rest, {"spread.legs", "spread.distances", "improved_spread.legs",
                                "improved_spread.distances", "tour_model.spanning_tree_residuals"});
  if (!tables.empty()) {
    try {
      return read_profile_file(YamlReader::parse(rest, name), tables, name);
    } catch (const InputError&) {
      // Reported below, as yaml-cpp reads the whole text.
    } catch (const LiftedTableError&) {
    }
  }
  return read_profile_file(YamlReader::parse(text, name), {}, name);
}

scheduling::PathProfile ProfileFile::path_profile(double cost, double v,
                                                  bool improved_order) const {
  return rescaled(improved_order && improved_profile ? *improved_profile : profile, cost, v);
}

std::optional<scheduling::PathProfile> ProfileFile::class_profile(double d, double cost, double v,
                                                                  bool improved_order) const {
  const std::optional<ProfileClasses>& cls =
      improved_order && improved_profile ? improved_classes : classes;
  if (!cls) return std::nullopt;
  return rescaled(cls->of(d), cost, v);
}

scheduling::PathProfile ProfileFile::rescaled(const scheduling::PathProfile& measured, double cost,
                                              double v) const {
  const double cost_scale = cost / expansion_cost.value_or(cost);
  const double time_scale = speed.value_or(v) / v;
  std::vector<scheduling::Breakpoint> points;
  for (const auto& p : measured.breakpoints())
    points.push_back({p.x * cost_scale, p.y * time_scale});
  scheduling::PathProfile rescaled = scheduling::PathProfile::piecewise(points);
  if (measured.has_complete_at())
    rescaled = rescaled.with_complete_at(measured.complete_at() * cost_scale);
  return rescaled;
}

namespace {

// A calibrated table at n, linear between its points (n within its range).
double table_at(const std::vector<std::pair<int, double>>& table, int n) {
  for (std::size_t i = 0; i + 1 < table.size(); ++i)
    if (table[i].first <= n && n <= table[i + 1].first) {
      const double t = static_cast<double>(n - table[i].first) /
                       static_cast<double>(table[i + 1].first - table[i].first);
      return table[i].second + t * (table[i + 1].second - table[i].second);
    }
  return table.front().second;
}

}  // namespace

std::optional<scheduling::TourProfile> ProfileFile::tour_for(int locations, double exchange_cost,
                                                             const TourKnowledge& known) const {
  const bool conditional =
      !tree_ratio.empty() && known.suffix_trees.size() > static_cast<std::size_t>(locations);
  const auto& table = conditional ? tree_ratio : kappa;
  const int width = known.width > 0 ? known.width : domain.width.value_or(0);
  const int height = known.height > 0 ? known.height : domain.height.value_or(0);
  if (table.empty() || lambda.empty() || (!conditional && (width <= 0 || height <= 0)))
    return std::nullopt;
  if (locations < table.front().first || locations > table.back().first) return std::nullopt;
  const scheduling::TourProfile probe(1, lambda, 1);
  if (!probe.calibrated_for(static_cast<std::size_t>(locations))) return std::nullopt;
  auto optimal = [&](int n) {
    if (conditional) return table_at(table, n) * known.suffix_trees[static_cast<std::size_t>(n)];
    return table_at(table, n) * std::sqrt(static_cast<double>(n) * width * height);
  };
  std::vector<scheduling::OptimalLengthPoint> lengths;
  for (int n = table.front().first; n <= locations; ++n)
    lengths.push_back({static_cast<std::size_t>(n), optimal(n)});
  return scheduling::TourProfile(optimal(locations), lambda, exchange_cost)
      .with_optimal_lengths(std::move(lengths));
}

std::vector<double> ProfileFile::tour_residuals(int locations) const {
  for (const auto& [n, quantiles] : tree_residuals)
    if (n == locations) return quantiles;
  return {};
}

ProfileFile load_profile_file(const std::string& path) {
  return parse_profile_file(YamlReader::read_file(path), path);
}

}  // namespace courier
