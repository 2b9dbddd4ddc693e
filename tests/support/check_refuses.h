#pragma once
// The usual test of an options struct's check(): the defaults with one field
// made bad are refused with an InputError, whose message names the field.
//
//   EXPECT_TRUE(check_refuses<ViewOptions>([](auto& o) { o.width = 5; }));
//   EXPECT_TRUE(check_refuses<PotentialFieldOptions>([](auto& o) { o.attractive_softening = 0.0; },
//                                                    "attractive-softening"));

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"

namespace tg::testing {

// Success when Options{} with `change` applied makes check() throw an
// InputError whose message contains `text` (any message when `text` is empty).
template <class Options, class Change>
::testing::AssertionResult check_refuses(Change&& change, const std::string& text = "") {
  Options options;
  change(options);
  try {
    options.check();
  } catch (const InputError& error) {
    const std::string message = error.what();
    if (message.find(text) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "message \"" << message << "\" lacks \"" << text << "\"";
  }
  return ::testing::AssertionFailure() << "check() accepted the changed options";
}

}  // namespace tg::testing
