// Capturing what a command prints on stdout in-process.
#pragma once

#include <gtest/gtest.h>

#include <exception>
#include <string>

namespace quadtune::testing {

// Runs f with stdout captured, releasing the capture whatever happens (gtest
// allows one capturer at a time); an exception is a failure, status -1.
template <class F>
int Captured(F f, std::string* out = nullptr) {
  ::testing::internal::CaptureStdout();
  int status = -1;
  try {
    status = f();
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what();
  }
  const std::string text = ::testing::internal::GetCapturedStdout();
  if (out) *out = text;
  return status;
}

}  // namespace quadtune::testing
