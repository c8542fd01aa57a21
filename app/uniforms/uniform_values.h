#pragma once
// The numbers in a uniform entry: how given values spread over its
// components and elements, where its default comes from, and which values
// set() accepts for it.
#include <string_view>
#include <vector>

#include "base/result.h"
#include "uniforms/uniform_entry.h"
#include "uniforms/uniform_groups.h"

namespace ps::live {

// A value as an entry of that kind stores it: bools 0 or 1, ints rounded,
// uints rounded and not below 0.
double normalise(double v, ScalarKind kind);

// `given` spread over an entry's components and elements: all of them as
// they are, one element's (for each element), or one number (every
// component; a matrix's diagonal). Empty when the count fits none of these.
std::vector<double> spread(const std::vector<double>& given, const UniformEntry& e);

// Sets e.defaultValue and e.defaultSource, first that applies: @default,
// the app's value, the program's texture units, zero (a matrix's identity,
// clamped into a @range).
void computeDefault(UniformEntry& e, const AppDefaults& app, const std::vector<int>& textureUnits);

// Whether `given` fits what UniformTable::set(fullName, given) would write
// into e: all of e's numbers, or one element's when `element` is set (its
// index already checked). Fails with the sentence set() returns.
Status checkValues(const UniformEntry& e, std::string_view fullName, bool element, const std::vector<double>& given);

}  // namespace ps::live
