// Fuzz entry points for the loaders of user files, shared by the libFuzzer
// targets (fuzz/*_fuzzer.cpp, clang only) and the regression test
// (tests/fuzz/fuzz_regression_test.cpp, any compiler), so a crash the fuzzer
// found is replayed by CI through exactly the same code.
//
// Each entry feeds the bytes to a loader and returns 0. The loaders' only
// documented failure is courier::InputError, which the entry catches; any
// other exception escapes (libFuzzer reports it as a crash, the test as a
// failure), and broken invariants of a successful load abort via
// fuzz_check. Why not catch everything: a std::bad_alloc or out_of_range
// from a loader is exactly the kind of bug we are hunting.
#pragma once

#include <cstddef>
#include <cstdint>

namespace courier::fuzz {

// Grid worlds built by fuzz_scenario are bounded to this many cells (and
// random-count deliveries to this many) so each input stays fast; larger
// sizes are still parsed and limit-checked, just not built. Bigger worlds
// are covered by the CLI tests (tests/cli/error_test.cpp).
inline constexpr long long kMaxFuzzWorldCells = 1 << 16;

// parse_scenario(text, "fuzz.yaml"), then build_world for grid scenarios
// with a random world within kMaxFuzzWorldCells (checking the world: start
// and deliveries free, distinct, in bounds, the given cells kept).
int fuzz_scenario(const std::uint8_t* data, std::size_t size);
// parse_profile_file(text, "fuzz-profile.yaml").
int fuzz_profile(const std::uint8_t* data, std::size_t size);
// parse_map and parse_scen on the same bytes; a parsed map must survive
// format_map -> parse_map unchanged, and scen problems lie in their bounds.
int fuzz_map(const std::uint8_t* data, std::size_t size);

}  // namespace courier::fuzz
