#include "cli/option_checks.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace ps::cli {

CLI::Validator oneOf(const std::vector<int>& allowed) {
  std::string listed, set;
  for (int v : allowed) {
    listed += (listed.empty() ? "" : ", ") + std::to_string(v);
    set += (set.empty() ? "" : ",") + std::to_string(v);
  }
  auto check = [allowed, listed](std::string& input) -> std::string {
    int value = 0;
    const char* end = input.data() + input.size();
    const auto [next, ec] = std::from_chars(input.data(), end, value);
    if (ec == std::errc() && next == end && std::find(allowed.begin(), allowed.end(), value) != allowed.end())
      return {};
    return "'" + input + "' is not one of " + listed;
  };
  return CLI::Validator(std::move(check), "{" + set + "}");
}

CLI::Validator aboveZero() {
  auto check = [](std::string& input) -> std::string {
    double value = 0.0;
    if (CLI::detail::lexical_cast(input, value) && std::isfinite(value) && value > 0.0) return {};
    return "must be above 0, got '" + input + "'";
  };
  return CLI::Validator(std::move(check), "POSITIVE");
}

CLI::Validator within(double lo, double hi) {
  auto check = [lo, hi](std::string& input) -> std::string {
    double value = 0.0;
    if (CLI::detail::lexical_cast(input, value) && std::isfinite(value) && value >= lo && value <= hi) return {};
    return "must be a number from " + CLI::detail::to_string(lo) + " to " + CLI::detail::to_string(hi) + ", got '" +
           input + "'";
  };
  return CLI::Validator(std::move(check), "FROM " + CLI::detail::to_string(lo) + " TO " + CLI::detail::to_string(hi));
}

}  // namespace ps::cli
