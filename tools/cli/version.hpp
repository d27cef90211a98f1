// The program's version: what `courier --version` prints after "courier ",
// and the `courier=` field of every batch job's fingerprint
// (tools/experiments/batch.hpp), so a journal or shard of another version is
// refused.
#pragma once

namespace courier {

inline constexpr const char* kCourierVersion = "0.1";

}  // namespace courier
