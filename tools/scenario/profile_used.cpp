#include "tools/scenario/profile_used.hpp"

#include <filesystem>

#include "tools/scenario/profile_yaml.hpp"

namespace courier {

ProfileUsed profile_used(const Scenario& s) {
  if (s.profile_file && s.auto_profile)
    return {"auto", std::filesystem::path(s.profile_file->name).stem().string()};
  if (s.profile_file) return {"file", s.profile_file->name};
  if (s.profile) return {"scenario", ""};
  return {"built-in", ""};
}

std::string to_string(const ProfileUsed& p) {
  return p.detail.empty() ? p.source : p.source + " " + p.detail;
}

Json to_json(const ProfileUsed& p) {
  Json j{{"source", p.source}};
  if (p.source == "file") j["file"] = p.detail;
  if (p.source == "auto") j["key"] = p.detail;
  return j;
}

}  // namespace courier
