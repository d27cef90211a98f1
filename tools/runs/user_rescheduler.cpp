#include "tools/runs/user_rescheduler.hpp"

#include <map>
#include <mutex>
#include <shared_mutex>
#include <stdexcept>
#include <string>

#include "scheduling/scheduler.hpp"

namespace courier {
namespace {

struct Factories {
  std::shared_mutex mutex;
  std::map<std::string, ReschedulerFactory, std::less<>> by_name;
};

Factories& factories() {
  static auto* f = new Factories();  // never destroyed: runs may outlive statics
  return *f;
}

bool built_in(const scheduling::SchedulerTraits& t) {
  return static_cast<int>(t.id) <= static_cast<int>(scheduling::SchedulerId::pr1_voc);
}

}  // namespace

void register_rescheduler(std::string_view scheduler, ReschedulerFactory factory) {
  const scheduling::SchedulerTraits* t = scheduling::find_scheduler(scheduler);
  if (t == nullptr)
    throw std::invalid_argument("no scheduler named '" + std::string(scheduler) +
                                "' is registered");
  if (built_in(*t))
    throw std::invalid_argument("the built-in scheduler " + std::string(scheduler) +
                                " keeps its own closed loop");
  if (!factory)
    throw std::invalid_argument("scheduler " + std::string(scheduler) + ": no rescheduler");
  Factories& f = factories();
  const std::unique_lock lock(f.mutex);
  f.by_name.insert_or_assign(std::string(scheduler), std::move(factory));
}

ReschedulerFactory registered_rescheduler(std::string_view scheduler) {
  Factories& f = factories();
  const std::shared_lock lock(f.mutex);
  const auto found = f.by_name.find(scheduler);
  return found != f.by_name.end() ? found->second : nullptr;
}

}  // namespace courier
