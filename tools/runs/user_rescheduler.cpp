#include "tools/runs/user_rescheduler.hpp"

#include <map>
#include <mutex>
#include <shared_mutex>
#include <stdexcept>
#include <string>
#include <utility>

#include "scheduling/scheduler.hpp"

namespace courier {
namespace {

struct Factories {
  std::shared_mutex mutex;
  std::map<scheduling::SchedulerId, ReschedulerFactory> by_id;
};

Factories& factories() {
  static auto* f = new Factories();  // never destroyed: runs may outlive statics
  return *f;
}

}  // namespace

void register_rescheduler(std::string_view scheduler, ReschedulerFactory factory) {
  const scheduling::SchedulerTraits* t = scheduling::find_scheduler(scheduler);
  if (t == nullptr)
    throw std::invalid_argument("no scheduler named '" + std::string(scheduler) +
                                "' is registered");
  if (scheduling::built_in(t->id))
    throw std::invalid_argument("the built-in scheduler " + std::string(scheduler) +
                                " keeps its own closed loop");
  if (!factory)
    throw std::invalid_argument("scheduler " + std::string(scheduler) + ": no rescheduler");
  Factories& f = factories();
  const std::unique_lock lock(f.mutex);
  f.by_id.insert_or_assign(t->id, std::move(factory));
}

ReschedulerFactory registered_rescheduler(scheduling::SchedulerId scheduler) {
  Factories& f = factories();
  const std::shared_lock lock(f.mutex);
  const auto found = f.by_id.find(scheduler);
  return found != f.by_id.end() ? found->second : nullptr;
}

}  // namespace courier
