#pragma once
// Option checks that say what is wrong in words. CLI11's own checks speak in
// their internals: a CheckedTransformer's "--readback: Check fast value in
// {async->0,sync->1} OR {0,1} FAILED", IsMember's bare "--samples: many",
// PositiveNumber's range up to 1.8e308 written out in full. These say
// "--readback: unknown readback 'fast' (async, sync)", "--samples: 'many' is not one
// of 0, 1, 2, 4, 8, 16", "--fps: must be above 0, got '0'".
#include <CLI/CLI.hpp>

#include <cctype>
#include <string>
#include <utility>
#include <vector>

namespace ps::cli {

template <class T>
using NamedChoices = std::vector<std::pair<std::string, T>>;  // lower-case names, in the order help lists them

// An option that takes one of a few names, case ignored: --readback async|sync.
// `noun` names what is chosen, for the message ("readback").
template <class T>
CLI::Option* addNamedChoice(CLI::App& app, const std::string& name, T& target, NamedChoices<T> choices,
                            const std::string& noun, const std::string& help) {
  std::string listed, typeName;
  for (const auto& choice : choices) {
    listed += (listed.empty() ? "" : ", ") + choice.first;
    typeName += (typeName.empty() ? "" : "|") + choice.first;
  }
  auto pick = [&target, choices = std::move(choices), name, noun, listed](const std::string& given) {
    std::string lower = given;
    for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
    for (const auto& choice : choices) {
      if (choice.first == lower) {
        target = choice.second;
        return;
      }
    }
    throw CLI::ValidationError(name, "unknown " + noun + " '" + given + "' (" + listed + ")");
  };
  return app.add_option_function<std::string>(name, std::move(pick), help)->type_name(typeName);
}

// An integer from a short list: --samples 0|1|2|4|8|16.
CLI::Validator oneOf(const std::vector<int>& allowed);

// A number above zero: --fps.
CLI::Validator aboveZero();

// A finite number from lo to hi: --time, --exposure. CLI11 reads "nan",
// "inf" and 1e40 (infinite as a float) as numbers, and a render at such a
// time quietly draws garbage.
CLI::Validator within(double lo, double hi);

}  // namespace ps::cli
