#include "tools/experiments/trial_record.hpp"

#include <fmt/format.h>

#include <array>
#include <stdexcept>

#include "tools/experiments/batch.hpp"

namespace courier {

static_assert(kLegClasses == 3, "trial_record_fields lists three classes of d");

std::span<const TrialField> trial_record_fields() {
  using R = TrialRecord;
  static constexpr std::array kFields{
      TrialField{"predicted", [](R& r) -> double& { return r.predicted; }, true},
      TrialField{"simulated", [](R& r) -> double& { return r.simulated; }, true},
      TrialField{"predicted_low", [](R& r) -> double& { return r.predicted_low; }, true},
      TrialField{"predicted_high", [](R& r) -> double& { return r.predicted_high; }, true},
      TrialField{"scheduled", [](R& r) -> double& { return r.scheduled; }, false},
      TrialField{"planning_used", [](R& r) -> double& { return r.planning_used; }, true},
      TrialField{"halfway_predicted", [](R& r) -> double& { return r.halfway_predicted; }, false},
      TrialField{"halfway_simulated", [](R& r) -> double& { return r.halfway_simulated; }, false},
      TrialField{"class_bound1", [](R& r) -> double& { return r.class_bounds[0]; }, false},
      TrialField{"class_bound2", [](R& r) -> double& { return r.class_bounds[1]; }, false},
      TrialField{"class1_legs", [](R& r) -> double& { return r.classes[0].legs; }, false},
      TrialField{"class1_predicted", [](R& r) -> double& { return r.classes[0].predicted; }, false},
      TrialField{"class1_simulated", [](R& r) -> double& { return r.classes[0].simulated; }, false},
      TrialField{"class1_absolute", [](R& r) -> double& { return r.classes[0].absolute; }, false},
      TrialField{"class2_legs", [](R& r) -> double& { return r.classes[1].legs; }, false},
      TrialField{"class2_predicted", [](R& r) -> double& { return r.classes[1].predicted; }, false},
      TrialField{"class2_simulated", [](R& r) -> double& { return r.classes[1].simulated; }, false},
      TrialField{"class2_absolute", [](R& r) -> double& { return r.classes[1].absolute; }, false},
      TrialField{"class3_legs", [](R& r) -> double& { return r.classes[2].legs; }, false},
      TrialField{"class3_predicted", [](R& r) -> double& { return r.classes[2].predicted; }, false},
      TrialField{"class3_simulated", [](R& r) -> double& { return r.classes[2].simulated; }, false},
      TrialField{"class3_absolute", [](R& r) -> double& { return r.classes[2].absolute; }, false},
      TrialField{"expansions", [](R& r) -> double& { return r.expansions; }, true},
      TrialField{"fallback_cells", [](R& r) -> double& { return r.fallback_cells; }, true},
      TrialField{"tour_given", [](R& r) -> double& { return r.tour_given; }, true},
      TrialField{"tour_driven", [](R& r) -> double& { return r.tour_driven; }, true},
  };
  return kFields;
}

std::string trial_records_text(std::span<const TrialRecord> records) {
  std::string text;
  for (const TrialRecord& record : records)
    for (const TrialField& f : trial_record_fields())
      text += fmt::format("{}{}", text.empty() ? "" : " ", f.value(record));
  return text;
}

std::vector<TrialRecord> parse_trial_records(const std::string& text, std::size_t count) {
  const std::vector<double> v = parse_numbers(text);
  const std::span<const TrialField> fields = trial_record_fields();
  if (v.size() != fields.size() * count)
    throw std::invalid_argument("trial record of wrong size: " + text);
  std::vector<TrialRecord> records(count);
  std::size_t i = 0;
  for (TrialRecord& record : records)
    for (const TrialField& f : fields) f.at(record) = v[i++];
  return records;
}

}  // namespace courier
