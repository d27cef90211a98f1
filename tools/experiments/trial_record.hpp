// TrialRecord: what one trial of a comparison measured under one scheduler,
// and its field table. run_trial writes a trial as
// its schedulers' records, one after another, each its fields in table
// order as numbers; summarise reads them back by the same table, and
// compare's CSV prints the fields marked for it, in table order.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace courier {

// Legs are classed by d at the calibration's tertiles (its spread's bounds).
inline constexpr std::size_t kLegClasses = 3;

// The legs of one class of d in one run: their count, predicted and
// simulated travel, and the sum of |predicted - simulated|.
struct LegClassSums {
  double legs = 0, predicted = 0, simulated = 0, absolute = 0;
};

struct TrialRecord {
  double predicted = 0, simulated = 0;           // completion
  double predicted_low = 0, predicted_high = 0;  // the 90% interval (low == high: none)
  double scheduled = 0;      // seconds the up-front schedule set aside for path planning
  double planning_used = 0;  // seconds path planning took
  // From the halfway arrival (the end of leg ceil(k / 2)) to the end.
  double halfway_predicted = 0, halfway_simulated = 0;
  // The class bounds of d (0, 0: the profile has no measured spread).
  std::array<double, kLegClasses - 1> class_bounds{};
  std::array<LegClassSums, kLegClasses> classes{};
  double expansions = 0;      // A* node expansions, every leg
  double fallback_cells = 0;  // cells moved by the fallback navigator
  // Manhattan length of the tour from the start through every delivery:
  // in the order given, and in the order driven (after any improvement).
  double tour_given = 0, tour_driven = 0;
};

// A trial record's field, every one a number, by reference (the reader
// writes through it); `csv`: a column of compare's CSV.
struct TrialField {
  std::string_view name;
  double& (*at)(TrialRecord&);
  bool csv = false;
  double value(const TrialRecord& r) const { return at(const_cast<TrialRecord&>(r)); }
};

std::span<const TrialField> trial_record_fields();

// The records' text: every field of each record, space-separated, in the
// shortest form that reads back to the same double.
std::string trial_records_text(std::span<const TrialRecord> records);
// Reads `count` records back; throws std::invalid_argument for a text of
// another size or anything but numbers.
std::vector<TrialRecord> parse_trial_records(const std::string& text, std::size_t count);

}  // namespace courier
