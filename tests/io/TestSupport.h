#pragma once
// Helpers shared by the io tests: the message of the InputError a call throws; the rows of a
// folder's EXPECTED.csv.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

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

/// The data rows of a table of expected results (one header row, blank lines skipped), as text:
/// each test splits its own columns.
inline std::vector<std::string> expectedRows(const std::filesystem::path& csv) {
    std::ifstream in(csv);
    EXPECT_TRUE(in) << csv;
    std::vector<std::string> rows;
    std::string line;
    std::getline(in, line);  // the column names
    while (std::getline(in, line))
        if (!line.empty())
            rows.push_back(line);
    return rows;
}

}  // namespace apsida::io::test
