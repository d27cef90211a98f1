// Output plumbing shared by the subcommands: JSON printing and whole-or-
// nothing file writes.
//
// JSON numbers are printed in the shortest form that reads back to the same
// double (nlohmann::json's default, Grisu2), as DESIGN.md promises.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "sim/grid.hpp"

namespace courier {

using Json = nlohmann::ordered_json;  // keys keep the order they were written in

inline Json to_json(Cell c) { return Json::array({c.x, c.y}); }

// Writes `content` to `path` through a temporary file in the same folder and
// a rename, so an interrupted run never leaves a half-written file that looks
// whole. Throws InputError naming the path when it cannot be written.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace courier
