// ProfileUsed: which profile a resolved scenario plans with, so that every
// output (run's and plan's text and JSON, the trace header and the replay
// page, compare's CSV) records it and a result can be traced to its model.
#pragma once

#include <string>

#include "tools/io/json.hpp"
#include "tools/scenario/scenario.hpp"

namespace courier {

struct ProfileUsed {
  // "built-in" (the standard world's), "scenario" (breakpoints written in
  // the scenario), "file" (`profile: {file: F}`) or "auto" (calibrated for
  // the scenario's kind of world, tools/experiments/auto_profile.hpp).
  std::string source;
  // file: the file as read (resolved against the scenario's folder); auto:
  // the hash of its cache key, which names its cache entry; else empty.
  std::string detail;
};

// Precondition: `s` is resolved (resolve_profile has run), else an auto
// scenario reads as "built-in".
ProfileUsed profile_used(const Scenario& s);

// "built-in", "scenario", "file F", "auto HASH": one word or two, for text.
std::string to_string(const ProfileUsed& p);
// {"source": S} with "file": F or "key": HASH where they apply.
Json to_json(const ProfileUsed& p);

}  // namespace courier
