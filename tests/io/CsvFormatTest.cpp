// The number rules of io/CsvFormat.h: fixed decimals whatever the C locale, "-0.0000" written as
// "0.0000", an empty field for a number that is not finite or not given; and formatDegrees, the one
// way an angle in radians becomes degree text, with the same rules.

#include "io/CsvFormat.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

namespace apsida::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = std::numbers::pi;

TEST(CsvFormat, FixedDecimalsAndNoNegativeZero) {
    EXPECT_EQ(formatFixed(1.5), "1.5000");
    EXPECT_EQ(formatFixed(2.0 / 3.0, 2), "0.67");
    EXPECT_EQ(formatFixed(-1.25, 1), "-1.2");  // round half to even, as to_chars
    EXPECT_EQ(formatFixed(-0.00004), "0.0000");
    EXPECT_EQ(formatFixed(-0.0, 0), "0");
    EXPECT_EQ(formatFixed(-0.00005, 4), "-0.0001");
    EXPECT_EQ(formatFixed(kNaN), "");
    EXPECT_EQ(formatFixed(kInf), "");
    EXPECT_EQ(formatFixed(std::optional<double>{}), "");
    EXPECT_EQ(formatFixed(std::optional<double>(3.0), 1), "3.0");
}

TEST(CsvFormat, IndependentOfTheCLocale) {
    // A locale with a decimal comma where the system has one; the text keeps its point.
    const std::string before = std::setlocale(LC_NUMERIC, nullptr);
    for (const char* name : {"de_DE.UTF-8", "ru_RU.UTF-8", "fr_FR.UTF-8"}) {
        if (std::setlocale(LC_NUMERIC, name) != nullptr)
            break;
    }
    EXPECT_EQ(formatFixed(1234.5678, 2), "1234.57");
    EXPECT_EQ(formatDegrees(kPi / 4.0, 3), "45.000");
    std::setlocale(LC_NUMERIC, before.c_str());
}

TEST(CsvFormat, DegreesFromRadians) {
    EXPECT_EQ(formatDegrees(kPi), "180.0000");
    EXPECT_EQ(formatDegrees(kPi / 3.0, 2), "60.00");
    EXPECT_EQ(formatDegrees(-kPi / 2.0, 1), "-90.0");
    EXPECT_EQ(formatDegrees(1.0, 6), "57.295780");
    EXPECT_EQ(formatDegrees(5.0 * kPi), "900.0000");  // no wrapping
    // A tiny negative angle is "0.0000", as formatFixed writes -0.0000.
    EXPECT_EQ(formatDegrees(-1e-9), "0.0000");
    EXPECT_EQ(formatDegrees(-1e-9), formatFixed(-1e-9 * 180.0 / kPi));
    EXPECT_EQ(formatDegrees(kNaN), "");
    EXPECT_EQ(formatDegrees(std::optional<double>{}), "");
    EXPECT_EQ(formatDegrees(std::optional<double>(kPi / 2.0), 3), "90.000");
}

}  // namespace
}  // namespace apsida::io
