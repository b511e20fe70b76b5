// The plain-text helpers every reader shares (io/Text.h): line ends LF, CRLF and a lone CR (the
// LAS 2.0 standard allows each; old Mac files use CR), and ASCII case folding of mnemonics.

#include <gtest/gtest.h>

#include "io/CsvTable.h"
#include "io/Text.h"

namespace apsida::io {
namespace {

TEST(Text, SplitLinesAtEveryLineEnd) {
    const auto lines = splitLines("a\nb\r\nc\rd");
    ASSERT_EQ(lines.size(), 4u);
    EXPECT_EQ(lines[0].text, "a");
    EXPECT_EQ(lines[1].text, "b");
    EXPECT_EQ(lines[2].text, "c");
    EXPECT_EQ(lines[3].text, "d");
    EXPECT_EQ(lines[3].number, 4u);
    // Empty lines count; a final line end adds no line.
    const auto blank = splitLines("x\n\ny\n");
    ASSERT_EQ(blank.size(), 3u);
    EXPECT_EQ(blank[1].text, "");
    EXPECT_EQ(blank[2].number, 3u);
    EXPECT_TRUE(splitLines("").empty());
}

TEST(Text, AsciiCase) {
    EXPECT_EQ(toLowerAscii("GyRo.DEG/H"), "gyro.deg/h");
    EXPECT_EQ(toUpperAscii("cp1251"), "CP1251");
    EXPECT_TRUE(equalsIgnoreCaseAscii("Accx", "ACCX"));
    EXPECT_FALSE(equalsIgnoreCaseAscii("ACCX", "ACCY"));
    EXPECT_FALSE(equalsIgnoreCaseAscii("ACC", "ACCX"));
    // Bytes beyond ASCII (UTF-8 Cyrillic) are left as they are.
    EXPECT_EQ(toLowerAscii("\xD0\x9C"), "\xD0\x9C");
}

TEST(Text, CsvLinesMayEndInALoneCr) {
    const CsvTable t = CsvTable::parse("# c\ra,b\r1,2\r3,x\r", "t.csv");
    ASSERT_EQ(t.rows().size(), 2u);
    EXPECT_EQ(t.headerLine(), 2u);
    EXPECT_EQ(t.rows()[1].line, 4u);
    EXPECT_DOUBLE_EQ(t.number(t.rows()[0], 1), 2.0);
}

}  // namespace
}  // namespace apsida::io
