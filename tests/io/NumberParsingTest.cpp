// parseDouble (io/NumberParsing.h) and trim (io/Text.h). The expected values are exact decimal
// literals written here by hand; what must be refused follows the header's contract: the whole text
// (blanks around allowed) is one number with a decimal point, "a finite or infinite double, or
// nothing".

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string_view>

#include "io/NumberParsing.h"
#include "io/Text.h"

namespace apsida::io {
namespace {

TEST(ParseDouble, PlainDecimals) {
    EXPECT_EQ(parseDouble("5.468"), 5.468);
    EXPECT_EQ(parseDouble("-2.033"), -2.033);
    EXPECT_EQ(parseDouble("0"), 0.0);
    EXPECT_EQ(parseDouble("42"), 42.0);
}

TEST(ParseDouble, LeadingPlusAccepted) {
    EXPECT_EQ(parseDouble("+5.5"), 5.5);
    EXPECT_EQ(parseDouble("+0.25"), 0.25);
    EXPECT_EQ(parseDouble("  +7  "), 7.0);
}

TEST(ParseDouble, Exponents) {
    EXPECT_EQ(parseDouble("1e3"), 1000.0);
    EXPECT_EQ(parseDouble("1E3"), 1000.0);
    EXPECT_EQ(parseDouble("2.5e-3"), 0.0025);
    EXPECT_EQ(parseDouble("-2.5E+2"), -250.0);
    EXPECT_EQ(parseDouble("+1.5e+01"), 15.0);
}

TEST(ParseDouble, SurroundingBlanksTrimmed) {
    EXPECT_EQ(parseDouble(" 3.25"), 3.25);
    EXPECT_EQ(parseDouble("3.25 "), 3.25);
    EXPECT_EQ(parseDouble("\t3.25\r\n"), 3.25);
    EXPECT_EQ(parseDouble("   -1e2\t"), -100.0);
}

TEST(ParseDouble, JunkRefused) {
    for (const std::string_view junk :
         {"",  "   ", "\t\r\n", "abc", "5x", "x5",  "1.2.3", "1,5",    "1 2", "+",
          "-", "++5", "--5",    "1e",  "e5", "1e+", "0x10",  "5.468;", "deg", "12,954"}) {
        EXPECT_FALSE(parseDouble(junk).has_value()) << "accepted '" << junk << "'";
    }
}

TEST(ParseDouble, RefusesTwoSigns) {
    // "+-5" is not a number (strtod and fast_float both refuse it); stripping the '+' must not
    // turn it into -5.
    EXPECT_FALSE(parseDouble("+-5").has_value());
    EXPECT_FALSE(parseDouble("+-0.5e1").has_value());
}

TEST(ParseDouble, InfinityIsADouble) {
    const auto inf = parseDouble("inf");
    ASSERT_TRUE(inf.has_value());
    EXPECT_TRUE(std::isinf(*inf));
    EXPECT_GT(*inf, 0.0);
    const auto minusInf = parseDouble("-inf");
    ASSERT_TRUE(minusInf.has_value());
    EXPECT_EQ(*minusInf, -std::numeric_limits<double>::infinity());
}

TEST(ParseDouble, NanIsNotAFiniteOrInfiniteDouble) {
    // The header promises "a finite or infinite double, or nothing": NaN is neither.
    EXPECT_FALSE(parseDouble("nan").has_value());
    EXPECT_FALSE(parseDouble("NaN").has_value());
}

TEST(Trim, RemovesBlanksOnBothSides) {
    EXPECT_EQ(trim("  a b \t\r\n"), "a b");
    EXPECT_EQ(trim("abc"), "abc");
    EXPECT_EQ(trim(" \t\r\n "), "");
    EXPECT_EQ(trim(""), "");
}

}  // namespace
}  // namespace apsida::io
