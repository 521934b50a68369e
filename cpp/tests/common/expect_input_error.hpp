// The bad-input contract in tests: a call throws pivotplan::InputError whose message names what
// was wrong.
#pragma once
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "pivotplan/common/error.hpp"

namespace pivotplan::test {

/// Runs f; expects an InputError whose message contains every needle. Returns the message
/// ("" if nothing or something else was thrown; the failure is recorded).
template <class F>
std::string expectInputError(F&& f, std::initializer_list<std::string> needles) {
  try {
    f();
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const auto& n : needles) EXPECT_NE(what.find(n), std::string::npos) << what;
    return what;
  }
  ADD_FAILURE() << "no InputError; expected one naming '" << *needles.begin() << "'";
  return "";
}

template <class F>
std::string expectInputError(F&& f, const std::string& needle) {
  return expectInputError(std::forward<F>(f), {needle});
}

}  // namespace pivotplan::test
