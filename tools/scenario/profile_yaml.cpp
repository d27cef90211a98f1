#include "tools/scenario/profile_yaml.hpp"

#include <filesystem>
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

ProfileFile parse_profile_file(const std::string& text, const std::string& name) {
  const YamlReader root = YamlReader::parse(text, name);
  root.allow_only({"profile", "improved_profile", "tour_profile", "tour_model", "calibration"});
  ProfileFile file{read_path_profile(root["profile"]),
                   std::nullopt,
                   std::nullopt,
                   std::nullopt,
                   {},
                   {},
                   std::nullopt,
                   std::nullopt};
  if (root.has("tour_model")) {
    const YamlReader model = root["tour_model"];
    model.allow_only({"kappa", "lambda"});
    for (const char* key : {"kappa", "lambda"}) {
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
        else
          file.lambda.push_back({static_cast<std::size_t>(n), value});
      }
    }
  }
  if (root.has("improved_profile"))
    file.improved_profile = read_path_profile(root["improved_profile"]);
  if (root.has("tour_profile")) file.tour_profile = read_tour_profile(root["tour_profile"]);
  if (root.has("calibration")) {
    const YamlReader calibration = root["calibration"];
    calibration.expect_map();  // free-form record of how it was measured
    if (calibration.has("expansion_cost"))
      file.expansion_cost = calibration["expansion_cost"].as_double(1e-12, 1e12);
    if (calibration.has("speed")) file.speed = calibration["speed"].as_double(1e-12, 1e12);
    if (calibration.has("paper_form"))
      file.paper_form = read_path_profile(calibration["paper_form"]);
  }
  return file;
}

ProfileFile load_profile_file(const std::string& path) {
  return parse_profile_file(YamlReader::read_file(path), path);
}

}  // namespace courier
