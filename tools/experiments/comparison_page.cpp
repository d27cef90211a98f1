#include "tools/experiments/comparison_page.hpp"

#include <stdexcept>
#include <string_view>

#include "tools/io/json.hpp"

namespace courier {
namespace detail {
// tools/experiments/comparison_page.html, compiled in by CMake.
std::string_view comparison_page_template();
}  // namespace detail

std::string comparison_page(const ComparisonSetup& setup, const ComparisonResult& r) {
  Json templates = Json::array();
  for (const Scenario& s : setup.templates) templates.push_back(s.name);
  Json trials = Json::array();
  const std::size_t count = trial_count(setup);
  for (std::size_t t = 0; t < count; ++t)
    trials.push_back(
        {{"scenario", setup.templates[t / static_cast<std::size_t>(setup.trials)].name},
         {"seed", trial_seed(setup, t)}});
  Json schedulers = Json::array();
  for (std::size_t k = 0; k < r.summaries.size(); ++k) {
    const SchedulerSummary& m = r.summaries[k];
    schedulers.push_back({{"label", m.label},
                          {"predicted", r.predicted[k]},
                          {"simulated", r.simulated[k]},
                          {"low", r.low[k]},
                          {"high", r.high[k]},
                          {"simulated_mean", m.simulated.value},
                          {"simulated_half_width", m.simulated.half_width},
                          {"simulated_sd", m.simulated_sd},
                          {"predicted_mean", m.predicted.value},
                          {"bias", m.bias.value},
                          {"bias_half_width", m.bias.half_width},
                          {"bias_fraction", m.bias_fraction},
                          {"mae", m.mean_absolute_error},
                          {"mae_fraction", m.mae_fraction},
                          {"r_squared", m.r_squared},
                          {"skill", m.skill ? Json(*m.skill) : Json(nullptr)}});
  }
  Json pairs = Json::array();
  for (const PairedComparison& c : r.pairs)
    pairs.push_back({{"a", c.a},
                     {"b", c.b},
                     {"difference", c.difference.value},
                     {"half_width", c.difference.half_width},
                     {"fraction", c.difference_fraction},
                     {"win_rate", c.win_rate},
                     {"identical", c.identical}});
  const Json data{{"templates", templates},
                  {"expansion_cost", setup.expansion_cost ? *setup.expansion_cost
                                                          : setup.templates.front().expansion_cost},
                  {"trials", trials},
                  {"schedulers", schedulers},
                  {"pairs", pairs}};
  const std::string text = dump_for_html(data);
  constexpr std::string_view kPlaceholder = "/*COURIER_DATA*/";
  std::string page(detail::comparison_page_template());
  const std::size_t at = page.find(kPlaceholder);
  if (at == std::string::npos)
    throw std::logic_error("the comparison page template has no data slot");
  page.replace(at, kPlaceholder.size(), text);
  return page;
}

}  // namespace courier
