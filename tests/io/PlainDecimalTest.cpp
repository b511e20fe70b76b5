// The fast row's number reader (io/NumberParsing.h, detail::parsePlainDecimal) must give, for every
// plain decimal it accepts, the very double a correctly rounded reader gives: the truth here is the
// C library's strtod (glibc: correctly rounded, another implementation than fast_float and than
// m / 10^k), compared bit for bit. Every other shape is left to the general parser (nullptr). And
// through readLas: a file of random tokens of every shape (plain, exponent, '+' sign, more digits
// than 15, NULL, -0) with CRLF line ends and no newline after the last row, read in pieces that
// split rows anywhere, holds strtod's value of each token.

#include <gtest/gtest.h>

#include <bit>
#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "io/LasReader.h"
#include "io/NumberParsing.h"

namespace apsida::io {
namespace {

namespace fs = std::filesystem;

std::uint64_t bits(double v) {
    return std::bit_cast<std::uint64_t>(v);
}

double strtodOf(std::string s) {
    for (char& c : s) {
        if (c == ',')
            c = '.';
    }
    return std::strtod(s.c_str(), nullptr);
}

std::string digits(std::mt19937_64& rng, int n) {
    std::string s;
    for (int i = 0; i < n; ++i)
        s += static_cast<char>('0' + rng() % 10);
    return s;
}

const char* parse(const std::string& s, char mark, double& v) {
    return detail::parsePlainDecimal(s.data(), s.data() + s.size(), mark, v);
}

TEST(PlainDecimal, EveryAcceptedNumberIsStrtodsDoubleBitForBit) {
    ASSERT_NE(std::setlocale(LC_NUMERIC, "C"), nullptr);
    std::mt19937_64 rng(17);
    std::size_t accepted = 0;
    for (int i = 0; i < 300000; ++i) {
        const int whole = 1 + static_cast<int>(rng() % 10);
        const int fraction = static_cast<int>(rng() % 10);  // 0: no mark
        const char mark = rng() % 4 == 0 ? ',' : '.';
        std::string s;
        if (rng() % 2)
            s += '-';
        s += digits(rng, whole);
        if (fraction > 0) {
            s += mark;
            s += digits(rng, fraction);
        }
        double v = 1.0;
        const char* end = parse(s, mark, v);
        if (whole + fraction > 15) {
            EXPECT_EQ(end, nullptr) << s;
            continue;
        }
        ASSERT_EQ(end, s.data() + s.size()) << s;
        EXPECT_EQ(bits(v), bits(strtodOf(s))) << s;
        ++accepted;
    }
    EXPECT_GT(accepted, 200000u);
}

TEST(PlainDecimal, ShapesOfTheRawLogs) {
    for (const std::string s :
         {"0.000", "10.000", "5710.170", "-0.0899006", "1.0003552", "212.85", "25.15", "-999.25",
          "0012.50", "123456789012345", "0.00000000000001", "9999999.99999999", "7"}) {
        double v = 0.0;
        ASSERT_EQ(parse(s, '.', v), s.data() + s.size()) << s;
        EXPECT_EQ(bits(v), bits(strtodOf(s))) << s;
    }
    double v = 1.0;
    ASSERT_NE(parse("-0.000", '.', v), nullptr);
    EXPECT_EQ(v, 0.0);
    EXPECT_TRUE(std::signbit(v)) << "-0 keeps its sign, as fast_float's";
}

TEST(PlainDecimal, StopsAtABlankOrATab) {
    const std::string s = "1.25 2.5\t3";
    double v = 0.0;
    const char* p = parse(s, '.', v);
    ASSERT_EQ(p, s.data() + 4);
    EXPECT_EQ(v, 1.25);
    p = detail::parsePlainDecimal(p + 1, s.data() + s.size(), '.', v);
    ASSERT_EQ(p, s.data() + 8);
    EXPECT_EQ(v, 2.5);
}

TEST(PlainDecimal, OtherShapesAreLeftToTheGeneralParser) {
    for (const std::string s :
         {"", "-", "+1", "+1.5", "1e5", "1.5E-3", ".5", "-.5", "1.", "1.5x", "1,5", "1.2.3", "0x10",
          "1234567890123456", "1.234567890123456", "nan", "inf", "-999.25abc", "1-2"}) {
        double v = 0.0;
        EXPECT_EQ(parse(s, '.', v), nullptr) << "'" << s << "'";
    }
    double v = 0.0;
    EXPECT_EQ(parse("1.5", ',', v), nullptr) << "a point where the mark is a comma";
}

/// One token of a data row: its text, and the value the reader must hold (strtod; NaN for NULL).
std::string token(std::mt19937_64& rng, double& expected) {
    std::string s;
    switch (rng() % 8) {
        case 0:  // NULL
            expected = std::nan("");
            return "-999.25";
        case 1:  // exponent
            s += digits(rng, 1);
            s += '.';
            s += digits(rng, 3);
            s += rng() % 2 ? "e-" : "e";
            s += std::to_string(rng() % 20);
            break;
        case 2:  // plus sign
            s += '+';
            s += digits(rng, 2);
            s += '.';
            s += digits(rng, 2);
            break;
        case 3:  // 18 digits: fast_float's
            s += digits(rng, 9);
            s += '.';
            s += digits(rng, 9);
            break;
        case 4:
            s = "-0.000";
            break;
        default:
            if (rng() % 2)
                s += '-';
            s += digits(rng, 1 + static_cast<int>(rng() % 5));
            s += '.';
            s += digits(rng, 1 + static_cast<int>(rng() % 7));
    }
    expected = strtodOf(s);
    return s;
}

TEST(PlainDecimal, ALogOfEveryShapeReadInAnyPiecesHoldsStrtodsValues) {
    std::mt19937_64 rng(4);
    const std::size_t rows = 400, curves = 4;
    std::vector<std::vector<double>> want(curves);
    std::string text =
        "~V\r\n VERS. 2.0 :\r\n WRAP. NO :\r\n~W\r\n NULL. -999.25 :\r\n~C\r\n T.S :\r\n A. :\r\n"
        " B. :\r\n C. :\r\n~A\r\n";
    for (std::size_t r = 0; r < rows; ++r) {
        want[0].push_back(static_cast<double>(r));
        text += std::to_string(r);
        for (std::size_t k = 1; k < curves; ++k) {
            double v = 0.0;
            text += rng() % 3 ? " " : "\t  ";
            text += token(rng, v);
            want[k].push_back(v);
        }
        if (r + 1 < rows)
            text += "\r\n";  // the last row has no line end
    }
    const fs::path p = fs::path(::testing::TempDir()) / "plain-decimal.las";
    {
        std::ofstream out(p, std::ios::binary);
        out << text;
    }
    for (std::size_t chunk : {std::size_t{3}, std::size_t{61}, std::size_t{1} << 20}) {
        const LasFile f = readLasChunked(p.string(), {}, chunk, std::size_t{1} << 20);
        ASSERT_EQ(f.rowCount(), rows) << chunk;
        for (std::size_t k = 0; k < curves; ++k) {
            for (std::size_t r = 0; r < rows; ++r) {
                const double got = f.curves[k].values[r];
                if (std::isnan(want[k][r]))
                    EXPECT_TRUE(std::isnan(got)) << "row " << r << " curve " << k;
                else
                    EXPECT_EQ(bits(got), bits(want[k][r])) << "row " << r << " curve " << k;
            }
        }
        EXPECT_EQ(f.rowLines.lineOf(rows - 1), 12 + rows - 1) << chunk;  // 11 header lines
    }
    fs::remove(p);
}

}  // namespace
}  // namespace apsida::io
