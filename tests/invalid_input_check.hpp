// Test support: run code that must throw InvalidInput and return the exception for inspection.
#pragma once

#include <gtest/gtest.h>
#include <string>

#include "hexaglide/invalid_input.hpp"

namespace hexaglide::test {

// Runs f, which must throw InvalidInput, and returns the exception. If it does not throw, the
// test fails and the returned error has pointer "<no exception>" so later checks fail too.
template <class F>
InvalidInput expect_invalid(F&& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InvalidInput, got another exception: " << e.what();
    return InvalidInput("<other exception>", "", "");
  }
  ADD_FAILURE() << "expected InvalidInput, nothing was thrown";
  return InvalidInput("<no exception>", "", "");
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace hexaglide::test
