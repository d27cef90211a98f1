// JSON output: the one Json type and the conversions the commands share.
//
// JSON numbers are printed in the shortest form that reads back to the same
// double (nlohmann::json's default, Grisu2), as docs/contracts.md promises.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "sim/grid.hpp"

namespace courier {

using Json = nlohmann::ordered_json;  // keys keep the order they were written in

inline Json to_json(Cell c) { return Json::array({c.x, c.y}); }

// The text of `j` (dump(indent)), after checking that every number in it is
// finite: a figure that came out infinite or NaN is an InputError (kind
// value) naming `input`, the file or option it was computed from, and the
// key; it is never printed.
std::string dump_checked(const Json& j, const std::string& input, int indent = -1);

// The text of `j` to inline in an HTML page's <script> element: every '<'
// (only ever inside strings) written as \u003c, which means the same to a
// JSON reader, so the data can never end the element early.
std::string dump_for_html(const Json& j);

}  // namespace courier
