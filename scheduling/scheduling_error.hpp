// SchedulingError: how scheduling/ reports a failure, with a code for the
// kind of failure, so that callers branch on the code, never on the wording
// (tools/ turns it into an InputError of the matching kind:
// tools/io/scheduling_failure.hpp). It is a std::invalid_argument, so code
// that only needs "the input was bad" catches it as one.
#pragma once

#include <stdexcept>
#include <string>

namespace courier::scheduling {

class SchedulingError : public std::invalid_argument {
 public:
  enum class Code {
    bad_argument,        // legs, profiles or parameters out of range or inconsistent
    uncalibrated,        // a calibrated table does not cover the input (lambda, D* for n)
    unknown_scheduler,   // no row of the scheduler table has the name
    needs_tour_profile,  // the scheduler improves the tour and was given no tour profile
  };

  SchedulingError(Code code, const std::string& what) : std::invalid_argument(what), code_(code) {}
  Code code() const { return code_; }

 private:
  Code code_;
};

}  // namespace courier::scheduling
