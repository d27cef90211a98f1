#include "tools/io/json.hpp"

#include <cmath>

#include "sim/input_error.hpp"

namespace courier {

namespace {

// The key path of the first non-finite number in `j`, if any.
bool find_non_finite(const Json& j, std::string& where) {
  if (j.is_number_float()) return !std::isfinite(j.get<double>());
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      if (find_non_finite(value, where)) {
        where = where.empty() ? key : key + "." + where;
        return true;
      }
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (find_non_finite(j[i], where)) {
        where =
            where.empty() ? "[" + std::to_string(i) + "]" : "[" + std::to_string(i) + "]." + where;
        return true;
      }
    }
  }
  return false;
}

}  // namespace

std::string dump_checked(const Json& j, const std::string& input, int indent) {
  std::string where;
  if (find_non_finite(j, where))
    throw InputError(input, 0, 0,
                     "the computed figure '" + where +
                         "' is not finite (overflow): check the input's magnitudes",
                     InputError::Kind::value);
  return j.dump(indent);
}

std::string dump_for_html(const Json& j) {
  const std::string json = j.dump();
  std::string text;
  text.reserve(json.size());
  for (const char c : json) {
    if (c == '<')
      text += "\\u003c";
    else
      text.push_back(c);
  }
  return text;
}

}  // namespace courier
