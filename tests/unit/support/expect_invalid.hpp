#pragma once
// One check for "bad parameters are rejected with a message naming the field", shared by the
// validation tables of every parameter struct.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace forehand::testing_support {

/// Asserts that `f()` throws std::invalid_argument whose message contains `field`.
template <class F>
void expect_invalid_naming(F&& f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "expected std::invalid_argument naming " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

}  // namespace forehand::testing_support
