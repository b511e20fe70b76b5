// CsvTable (io/CsvTable.h) on hand-written text: the expected cells and line numbers are read off
// the literals below, and the error texts are the "FILE:LINE: what" / "FILE: what" forms of
// shared/spec/cli.md ("Exit codes and messages"). The file-based cases use the seed paper's bench
// table as shipped in resources/samples/paper-bench-table.csv (header on line 6, 10 rows).

#include "io/CsvTable.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "TestSupport.h"
#include "io/InputError.h"

namespace apsida::io {
namespace {

using test::inputErrorLineOf;
using test::inputErrorOf;

const std::string kPaperTable =
    std::string(APSIDA_RESOURCES_DIR) + "/samples/paper-bench-table.csv";
const std::string kDataDir = APSIDA_TEST_DATA_DIR;

std::string writeTempFile(const std::string& name, const std::string& bytes) {
    const auto path = std::filesystem::path(::testing::TempDir()) / name;
    std::ofstream out(path, std::ios::binary);
    out << bytes;
    return path.string();
}

TEST(CsvTableParse, HeaderAndRows) {
    const auto t = CsvTable::parse("a,b,c\n1,2,3\n4,5,6\n", "t.csv");
    EXPECT_EQ(t.path(), "t.csv");
    EXPECT_EQ(t.header(), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(t.headerLine(), 1u);
    ASSERT_EQ(t.rows().size(), 2u);
    EXPECT_EQ(t.rows()[0].line, 2u);
    EXPECT_EQ(t.rows()[0].cells, (std::vector<std::string>{"1", "2", "3"}));
    EXPECT_EQ(t.rows()[1].line, 3u);
    EXPECT_EQ(t.rows()[1].cells, (std::vector<std::string>{"4", "5", "6"}));
}

TEST(CsvTableParse, CommentsAndBlankLinesSkippedButCounted) {
    const std::string text =
        "# comment on line 1\n"
        "\n"
        "   # indented comment, line 3\n"
        "a,b\n"   // 4
        " \t \n"  // 5: blanks only
        "1,2\n"   // 6
        "# between, 7\n"
        "\n"    // 8
        "3,4";  // 9: no final newline
    const auto t = CsvTable::parse(text, "t.csv");
    EXPECT_EQ(t.header(), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(t.headerLine(), 4u);
    ASSERT_EQ(t.rows().size(), 2u);
    EXPECT_EQ(t.rows()[0].line, 6u);
    EXPECT_EQ(t.rows()[1].line, 9u);
    EXPECT_EQ(t.rows()[1].cells, (std::vector<std::string>{"3", "4"}));
}

TEST(CsvTableParse, Utf8ByteOrderMarkDropped) {
    const auto t = CsvTable::parse(
        "\xEF\xBB\xBF"
        "w0_1,w90\n1,2\n",
        "t.csv");
    ASSERT_EQ(t.header().size(), 2u);
    EXPECT_EQ(t.header()[0], "w0_1");
    EXPECT_TRUE(t.findColumn("w0_1").has_value());
    EXPECT_EQ(t.headerLine(), 1u);
}

TEST(CsvTableParse, ByteOrderMarkBeforeAComment) {
    const auto t = CsvTable::parse("\xEF\xBB\xBF# comment\nx,y\n1,2\n", "t.csv");
    EXPECT_EQ(t.header(), (std::vector<std::string>{"x", "y"}));
    EXPECT_EQ(t.headerLine(), 2u);
}

TEST(CsvTableParse, CrlfLineEndings) {
    const auto t = CsvTable::parse("# c\r\na,b\r\n\r\n1,2.5\r\n3,4\r\n", "t.csv");
    EXPECT_EQ(t.header(), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(t.headerLine(), 2u);
    ASSERT_EQ(t.rows().size(), 2u);
    EXPECT_EQ(t.rows()[0].line, 4u);
    EXPECT_EQ(t.rows()[0].cells, (std::vector<std::string>{"1", "2.5"}));
    EXPECT_EQ(t.rows()[1].line, 5u);
    EXPECT_EQ(t.number(t.rows()[0], 1), 2.5);
}

TEST(CsvTableParse, CellsTrimmed) {
    const auto t = CsvTable::parse(" a , b\t\n 1 ,\t2 \n", "t.csv");
    EXPECT_EQ(t.header(), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(t.rows()[0].cells, (std::vector<std::string>{"1", "2"}));
}

TEST(CsvTableParse, QuotedFields) {
    const auto t = CsvTable::parse(
        "name,note,value\n"
        "\"a,b\",\"he said \"\"hi\"\"\",1\n"
        "\"\",plain,2\n",
        "t.csv");
    ASSERT_EQ(t.rows().size(), 2u);
    EXPECT_EQ(t.rows()[0].cells, (std::vector<std::string>{"a,b", "he said \"hi\"", "1"}));
    EXPECT_EQ(t.rows()[1].cells, (std::vector<std::string>{"", "plain", "2"}));
    EXPECT_EQ(t.number(t.rows()[0], 2), 1.0);
}

TEST(CsvTableParse, QuotedHeaderName) {
    const auto t = CsvTable::parse("\"w0_1\",\"w90\"\n1,2\n", "t.csv");
    EXPECT_EQ(t.findColumn("w90"), 1u);
}

TEST(CsvTableParse, UnterminatedQuoteNamesFileAndLine) {
    const std::string msg = inputErrorOf([] { CsvTable::parse("# c\na,b\n\"1,2\n", "t.csv"); });
    EXPECT_EQ(msg, "t.csv:3: unterminated quoted field");
}

TEST(CsvTableParse, OtherDelimiter) {
    const auto t = CsvTable::parse("a;b\n1,5;2\n", "t.csv", ';');
    EXPECT_EQ(t.header(), (std::vector<std::string>{"a", "b"}));
    EXPECT_EQ(t.rows()[0].cells, (std::vector<std::string>{"1,5", "2"}));
}

TEST(CsvTableParse, EmptyTextIsAnEmptyFile) {
    EXPECT_EQ(inputErrorOf([] { CsvTable::parse("", "t.csv"); }), "t.csv: the file is empty");
    EXPECT_EQ(inputErrorOf([] { CsvTable::parse(" \n\r\n\t\n", "t.csv"); }),
              "t.csv: the file is empty");
    EXPECT_EQ(inputErrorOf([] { CsvTable::parse("\xEF\xBB\xBF", "t.csv"); }),
              "t.csv: the file is empty");
    EXPECT_EQ(inputErrorLineOf([] { CsvTable::parse("", "t.csv"); }), 0);
}

TEST(CsvTableParse, OnlyCommentsHasNoHeader) {
    const std::string msg = inputErrorOf([] { CsvTable::parse("# a\n# b\n\n", "t.csv"); });
    EXPECT_EQ(msg, "t.csv: no header line");
}

TEST(CsvTableColumns, FindColumn) {
    const auto t = CsvTable::parse("a, b ,c\n", "t.csv");
    EXPECT_EQ(t.findColumn("a"), 0u);
    EXPECT_EQ(t.findColumn("b"), 1u);
    EXPECT_EQ(t.findColumn("c"), 2u);
    EXPECT_FALSE(t.findColumn("d").has_value());
    EXPECT_FALSE(t.findColumn("A").has_value());  // exact, case-sensitive
    EXPECT_EQ(t.requireColumn("c"), 2u);
}

TEST(CsvTableColumns, MissingColumnNamesFileAndHeaderLine) {
    const auto t = CsvTable::parse("# one\n# two\na,b\n1,2\n", "dir/t.csv");
    EXPECT_EQ(inputErrorOf([&] { (void)t.requireColumn("x"); }), "dir/t.csv:3: missing column 'x'");
    EXPECT_EQ(inputErrorLineOf([&] { (void)t.requireColumn("x"); }), 3);
}

TEST(CsvTableNumbers, ParsesCells) {
    const auto t = CsvTable::parse("a,b,c\n1.5,-2e3,+4\n", "t.csv");
    const auto& row = t.rows().at(0);
    EXPECT_EQ(t.number(row, 0), 1.5);
    EXPECT_EQ(t.number(row, 1), -2000.0);
    EXPECT_EQ(t.number(row, 2), 4.0);
}

TEST(CsvTableNumbers, NotANumberNamesFileLineColumnAndText) {
    const auto t = CsvTable::parse("# c\na,b\n1,2\n\n3,abc\n", "t.csv");
    const auto& row = t.rows().at(1);
    ASSERT_EQ(row.line, 5u);
    const std::string msg = inputErrorOf([&] { (void)t.number(row, 1); });
    EXPECT_EQ(msg.rfind("t.csv:5: ", 0), 0u) << msg;
    EXPECT_NE(msg.find("'b'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("abc"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not a number"), std::string::npos) << msg;
    // optionalNumber refuses text in the same words.
    EXPECT_EQ(inputErrorOf([&] { (void)t.optionalNumber(row, 1); }), msg);
}

TEST(CsvTableNumbers, EmptyCell) {
    const auto t = CsvTable::parse("a,b\n1,\n", "t.csv");
    const auto& row = t.rows().at(0);
    EXPECT_FALSE(t.optionalNumber(row, 1).has_value());
    EXPECT_EQ(t.optionalNumber(row, 0), 1.0);
    EXPECT_EQ(inputErrorOf([&] { (void)t.number(row, 1); }), "t.csv:2: column 'b' is empty");
}

TEST(CsvTableNumbers, ShortRowNamesLine) {
    const auto t = CsvTable::parse("a,b,c\n1,2,3\n4,5\n", "t.csv");
    EXPECT_EQ(inputErrorOf([&] { (void)t.number(t.rows().at(1), 2); }),
              "t.csv:3: expected 3 values, found 2");
}

TEST(CsvTableRead, MissingFile) {
    const std::string path = kDataDir + "/bench/does-not-exist.csv";
    const std::string msg = inputErrorOf([&] { CsvTable::read(path); });
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find("cannot open"), std::string::npos) << msg;
    EXPECT_EQ(inputErrorLineOf([&] { CsvTable::read(path); }), 0);
}

TEST(CsvTableRead, EmptyFile) {
    const std::string path = kDataDir + "/bench/empty.csv";
    ASSERT_TRUE(std::filesystem::exists(path));
    EXPECT_EQ(inputErrorOf([&] { CsvTable::read(path); }), path + ": the file is empty");
}

TEST(CsvTableRead, PaperBenchTable) {
    const auto t = CsvTable::read(kPaperTable);
    EXPECT_EQ(t.path(), kPaperTable);
    EXPECT_EQ(t.headerLine(), 6u);
    EXPECT_EQ(t.header().size(), 9u);
    EXPECT_EQ(t.findColumn("dA_deg"), 8u);
    ASSERT_EQ(t.rows().size(), 10u);
    EXPECT_EQ(t.rows().front().line, 7u);
    EXPECT_EQ(t.rows().back().line, 16u);
    EXPECT_EQ(t.number(t.rows().back(), 0), 90.0);
    EXPECT_EQ(t.number(t.rows().back(), 5), 13.262);
}

TEST(CsvTableRead, BomAndCrlfFromAFile) {
    const std::string path =
        writeTempFile("apsida-bom-crlf.csv", "\xEF\xBB\xBF# c\r\nx,y\r\n1,2\r\n\r\n3,4\r\n");
    const auto t = CsvTable::read(path);
    EXPECT_EQ(t.header(), (std::vector<std::string>{"x", "y"}));
    ASSERT_EQ(t.rows().size(), 2u);
    EXPECT_EQ(t.rows()[1].line, 5u);
    EXPECT_EQ(t.number(t.rows()[1], 1), 4.0);
}

}  // namespace
}  // namespace apsida::io
