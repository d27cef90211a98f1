#include "tools/examples/user_profile.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "scheduling/sampled_profile.hpp"
#include "tools/scenario/profile_yaml.hpp"

namespace courier::examples {

scheduling::PathProfile exponential_profile(double a, double b, double tau, double speed) {
  if (!(a > 0 && b >= a && tau > 0 && speed > 0))
    throw std::invalid_argument("exponential profile: need 0 < a <= b, tau > 0, speed > 0");
  std::vector<double> x;
  for (int k = 0; k <= 24; ++k) x.push_back(tau * k / 4.0);
  return scheduling::sampled_profile(
      [=](double t) { return (a + (b - a) * std::exp(-t / tau)) / speed; }, x);
}

scheduling::PathProfile profile_from_file(const std::string& path) {
  return load_profile_file(path).profile;
}

}  // namespace courier::examples
