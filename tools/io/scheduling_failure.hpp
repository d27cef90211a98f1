// A scheduling/ failure as bad input: the SchedulingError's code
// (scheduling/scheduling_error.hpp) decides the InputError kind, so the same
// condition arrives as the same kind wherever it is found: a tour model
// that does not cover the tour's n is `uncalibrated` whether the scenario
// loader or the scheduler finds it.
#pragma once

#include <string>

#include "scheduling/scheduling_error.hpp"
#include "sim/input_error.hpp"

namespace courier {

inline InputError::Kind input_error_kind(scheduling::SchedulingError::Code code) {
  switch (code) {
    case scheduling::SchedulingError::Code::uncalibrated:
      return InputError::Kind::uncalibrated;
    case scheduling::SchedulingError::Code::bad_argument:
    case scheduling::SchedulingError::Code::unknown_scheduler:
    case scheduling::SchedulingError::Code::needs_tour_profile:
      break;
  }
  return InputError::Kind::value;
}

// The InputError naming `file` that reports `e`.
inline InputError input_error(const std::string& file, const scheduling::SchedulingError& e) {
  return InputError(file, 0, 0, e.what(), input_error_kind(e.code()));
}

}  // namespace courier
