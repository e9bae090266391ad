#ifndef mfExpectInputError_h
#define mfExpectInputError_h
// The check of the kernel's error contract (bad input throws mf::InputError with a message that
// names what is wrong), for the kernel and the filter tests. Header-only: it needs GoogleTest,
// which the test programs link and the support library does not.
#include "mfError.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <string>

namespace mftest {
/// Expects f() to throw mf::InputError whose message contains every string in `parts`.
template<typename F>
void expectInputError(F&& f, std::initializer_list<std::string> parts)
{
  try {
    f();
    ADD_FAILURE() << "no mf::InputError thrown";
  } catch (const mf::InputError& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) {
      EXPECT_NE(msg.find(p), std::string::npos) << "message '" << msg << "' lacks '" << p << "'";
    }
  }
}
} // namespace mftest

#endif
