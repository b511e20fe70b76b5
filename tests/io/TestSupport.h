#pragma once
// Helpers shared by the io tests: the message of the InputError a call throws.

#include <gtest/gtest.h>

#include <string>

#include "io/InputError.h"

namespace apsida::io::test {

/// Runs f and returns the what() of the InputError it throws; fails the test (and returns "")
/// when it throws nothing or something else.
template <class F>
std::string inputErrorOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "threw something other than InputError: " << e.what();
        return {};
    }
    ADD_FAILURE() << "threw nothing";
    return {};
}

/// The line an InputError thrown by f carries (0 where none applies); -1 when none is thrown.
template <class F>
long inputErrorLineOf(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return static_cast<long>(e.line());
    } catch (...) {
    }
    return -1;
}

}  // namespace apsida::io::test
