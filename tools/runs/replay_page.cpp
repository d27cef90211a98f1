#include "tools/runs/replay_page.hpp"

#include <stdexcept>
#include <string_view>

namespace courier {
namespace detail {
// The page's HTML with its script and style: tools/runs/replay_page.html,
// compiled in by CMake (replay_page_text.cpp.in).
std::string_view replay_page_template();
}  // namespace detail

namespace {

constexpr std::string_view kPlaceholder = "/*COURIER_DATA*/";

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument(what); }

const Json& field(const Json& record, const char* key) {
  if (!record.is_object()) bad("expected a JSON object");
  const auto it = record.find(key);
  if (it == record.end()) bad(std::string("missing '") + key + "'");
  return *it;
}

double number(const Json& record, const char* key) {
  const Json& v = field(record, key);
  if (!v.is_number()) bad(std::string("'") + key + "' must be a number");
  return v.get<double>();
}

long long integer(const Json& record, const char* key, long long low) {
  const Json& v = field(record, key);
  if (!v.is_number_integer() || v.get<long long>() < low)
    bad(std::string("'") + key + "' must be an integer >= " + std::to_string(low));
  return v.get<long long>();
}

// [x, y] inside the world.
void cell(const Json& record, const char* key, long long width, long long height) {
  const Json& v = field(record, key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer() ||
      v[0].get<long long>() < 0 || v[1].get<long long>() < 0 || v[0].get<long long>() >= width ||
      v[1].get<long long>() >= height)
    bad(std::string("'") + key + "' must be a cell [x, y] of the " + std::to_string(width) + " x " +
        std::to_string(height) + " world");
}

std::string base64(const std::string& bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const auto byte = [&](std::size_t k) {
      return k < bytes.size() ? static_cast<unsigned>(static_cast<unsigned char>(bytes[k])) : 0u;
    };
    const unsigned n = byte(i) << 16 | byte(i + 1) << 8 | byte(i + 2);
    out += kDigits[n >> 18 & 63];
    out += kDigits[n >> 12 & 63];
    out += i + 1 < bytes.size() ? kDigits[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
  }
  return out;
}

}  // namespace

ReplayPage::ReplayPage(const Json& header) : header_(header) {
  if (!header.is_object() || header.contains("event"))
    bad("the first line must be the trace's header (a trace written by this version of courier)");
  const long long width = integer(header, "width", 1), height = integer(header, "height", 1);
  for (const char* key : {"scenario", "scheduler"})
    if (!field(header, key).is_string()) bad(std::string("'") + key + "' must be a string");
  integer(header, "seed", 0);
  cell(header, "start", width, height);
  const Json& deliveries = field(header, "deliveries");
  if (!deliveries.is_array()) bad("'deliveries' must be an array of cells");
  const Json& plan = field(header, "plan");
  number(plan, "predicted_completion");
  for (const char* key : {"legs", "processor"})
    if (!field(plan, key).is_array()) bad(std::string("'plan.") + key + "' must be an array");
  for (const Json& slice : plan["processor"]) {
    number(slice, "start");
    number(slice, "end");
  }
  for (const Json& leg : plan["legs"]) {
    number(leg, "begin");
    number(leg, "end");
  }
  if (const auto it = plan.find("prediction_interval"); it != plan.end())
    if (!it->is_array() || it->size() != 2 || !(*it)[0].is_number() || !(*it)[1].is_number())
      bad("'plan.prediction_interval' must be [low, high] in seconds");
  const Json& rows = field(header, "grid");
  if (!rows.is_array() || static_cast<long long>(rows.size()) != height)
    bad("'grid' must have " + std::to_string(height) + " rows");
  grid_.assign(static_cast<std::size_t>((width * height + 7) / 8), '\0');
  std::size_t i = 0;
  for (const Json& row : rows) {
    if (!row.is_string() ||
        static_cast<long long>(row.get_ref<const std::string&>().size()) != width)
      bad("every 'grid' row must be a string of " + std::to_string(width) + " cells");
    for (const char c : row.get_ref<const std::string&>()) {
      if (c != '.' && c != '@') bad("'grid' cells must be '.' (free) or '@' (blocked)");
      if (c == '@') grid_[i / 8] = static_cast<char>(grid_[i / 8] | (1 << (i % 8)));
      ++i;
    }
  }
  header_.erase("grid");
  moves_ = {{"t", Json::array()},    {"x", Json::array()},   {"y", Json::array()},
            {"plan", Json::array()}, {"leg", Json::array()}, {"event", Json::array()}};
  events_ = Json::array();
  decisions_ = Json::array();
}

void ReplayPage::add(const Json& r) {
  const long long width = header_["width"], height = header_["height"];
  const auto event = static_cast<std::uint64_t>(integer(r, "event", 1));
  const double time = number(r, "time");
  const long long leg = integer(r, "leg", 0);
  cell(r, "robot", width, height);
  const Json& kind = field(r, "kind");
  if (event < last_event_ || time < end_) bad("records must be in the order of their events");
  last_event_ = event;
  end_ = time;
  // A closed loop decided here (an arrival's move or a slice's end).
  if (const auto it = r.find("predicted_completion"); it != r.end()) {
    if (!it->is_number()) bad("'predicted_completion' must be a number");
    decisions_.push_back({{"time", time}, {"predicted", *it}});
  }
  if (kind == "move") {
    if (!field(r, "along_plan").is_boolean()) bad("'along_plan' must be true or false");
    moves_["t"].push_back(time);
    moves_["x"].push_back(r["robot"][0]);
    moves_["y"].push_back(r["robot"][1]);
    moves_["plan"].push_back(r["along_plan"].get<bool>() ? 1 : 0);
    moves_["leg"].push_back(leg);
    moves_["event"].push_back(event);
    return;
  }
  if (kind == "slice_end") {
    number(r, "start");
    number(r, "used");
    const Json& slice = field(r, "slice");
    if (slice == "path") {
      integer(r, "expansions", 0);
      field(r, "scheduled");
    } else if (slice != "tour") {
      bad("'slice' must be \"path\" or \"tour\"");
    }
  } else if (kind == "depart") {
    cell(r, "to", width, height);
    for (const char* key : {"distance", "predicted_begin", "predicted_end"}) number(r, key);
    if (!field(r, "path").is_array()) bad("'path' must be an array of cells");
  } else if (kind == "arrival") {
    integer(r, "planned_cells", 0);
    integer(r, "fallback_cells", 0);
  } else {
    bad("unknown 'kind' " + kind.dump());
  }
  events_.push_back(r);
}

Json ReplayPage::data() const {
  return {{"header", header_}, {"grid", base64(grid_)},   {"moves", moves_},
          {"events", events_}, {"decisions", decisions_}, {"end", end_}};
}

std::string ReplayPage::html() const {
  const ReplayPage* self = this;
  return replay_html({&self, 1});
}

std::string replay_html(std::span<const ReplayPage* const> runs) {
  if (runs.empty()) throw std::invalid_argument("a replay page needs at least one run");
  Json list = Json::array();
  for (const ReplayPage* run : runs) list.push_back(run->data());
  const std::string text = dump_for_html(Json{{"runs", std::move(list)}});
  std::string page(detail::replay_page_template());
  const std::size_t at = page.find(kPlaceholder);
  if (at == std::string::npos) throw std::logic_error("the replay page template has no data slot");
  page.replace(at, kPlaceholder.size(), text);
  return page;
}

}  // namespace courier
