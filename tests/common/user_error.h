#pragma once
// What a test expects a call to refuse: the message of the core::UserError it throws.

#include <string>

#include "core/status.h"

namespace omniumi::test_util {

// The message of the core::UserError `f` throws ("" if it throws none).
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const core::UserError& e) {
    return e.what();
  }
  return "";
}

}  // namespace omniumi::test_util
