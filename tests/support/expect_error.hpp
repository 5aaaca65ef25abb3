// expect_error.hpp - the one check of a refusal: dt3::Error with the documented code and a
// one-line message that names the problem.
#pragma once

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

#include "dt3/error.hpp"

namespace dt3::test {

// Runs f, expecting dt3::Error with `code` and a one-line message containing every needle.
template <class F>
void expect_refused(F&& f, ErrorCode code, std::initializer_list<std::string> needles) {
  try {
    f();
    ADD_FAILURE() << "expected ErrorCode " << static_cast<int>(code) << ", nothing thrown";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(static_cast<int>(e.code()), static_cast<int>(code)) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "not one line: " << what;
    for (const std::string& needle : needles)
      EXPECT_NE(what.find(needle), std::string::npos) << "lacks '" << needle << "': " << what;
  }
}

}  // namespace dt3::test
