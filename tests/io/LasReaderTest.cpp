// The LAS reader (io/LasReader.h). The unit tests parse small texts written here, one rule of
// CWLS LAS 2.0 (and of shared/spec/raw-log.md) each; the expected values are read off the literals.
// The conformance tests run every file of shared/reference/las-corpus (lasio's example files) and
// hold each to shared/reference/las-corpus/EXPECTED.md: the files listed there are read and a few
// values are checked against the file's own text (first and last value of the first and last
// curve, the curve count, STRT/STOP/NULL from a table below), not_a_las_file.las is refused with a
// message, and no file crashes or takes more than a few seconds.

#include "io/LasReader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "TestSupport.h"
#include "io/InputError.h"
#include "io/NumberParsing.h"
#include "io/Text.h"
#include "io/TextEncoding.h"

namespace apsida::io {
namespace {

using test::inputErrorLineOf;
using test::inputErrorOf;

const Warning* warningOf(const LasFile& f, WarningKind kind) {
    for (const Warning& w : f.warnings)
        if (w.kind == kind)
            return &w;
    return nullptr;
}

// --- Small texts ----------------------------------------------------------------------------

/// A LAS 2.0 file: ~V (wrap), ~W with STRT/STOP/NULL, the curve lines and the data lines.
std::string las(const std::string& curves, const std::string& data, const std::string& wrap = "NO",
                const std::string& stop = "2.0", const std::string& null = "-999.25") {
    return "~VERSION INFORMATION\n"                        // 1
           " VERS.   2.0 : CWLS LOG ASCII STANDARD 2.0\n"  // 2
           " WRAP.   " +
           wrap +
           " : one line per step\n"  // 3
           "~WELL INFORMATION\n"     // 4
           " STRT.S  1.0 : start\n"  // 5
           " STOP.S  " +
           stop +
           " : stop\n"              // 6
           " STEP.S  1.0 : step\n"  // 7
           " NULL.   " +
           null +
           " : null value\n"         // 8
           "~CURVE INFORMATION\n" +  // 9
           curves +
           "~A\n" + data;
}

const std::string kTwoCurves = " TIME.S : elapsed time\n GYRO.DEG/H : gyro rate\n";  // 10, 11
// ~A is line 12, data from line 13.

LasFile parse(const std::string& text, const LasReadOptions& options = {}) {
    return parseLas(text, "t.las", options);
}

TEST(LasSections, ByFirstLetterAfterTheTilde) {
    const std::string text =
        "~Vxyz\n VERS. 2.0 :\n WRAP. NO :\n~Wonderful well\n NULL. -999.25 :\n"
        "~Curvy\n TIME.S :\n~Pets\n BHT .DEGC 35.5 : temperature\n~Oh, other\nfree text\n"
        "  indented\n~Zebra section\nkept as text\n~Ascii data\n1.0\n";
    const LasFile f = parse(text);
    EXPECT_EQ(f.versionSection.title, "Vxyz");
    EXPECT_EQ(f.wellSection.title, "Wonderful well");
    EXPECT_EQ(f.curveSection.line, 6u);
    ASSERT_NE(f.parameterSection.find("BHT"), nullptr);
    EXPECT_EQ(f.parameterNumber("BHT"), 35.5);
    EXPECT_EQ(f.otherSection.text, "free text\n  indented");
    ASSERT_EQ(f.extraSections.size(), 1u);
    EXPECT_EQ(f.extraSections[0].title, "Zebra section");
    EXPECT_EQ(f.extraSections[0].text, "kept as text");
    EXPECT_EQ(f.dataSection.line, 15u);
    ASSERT_EQ(f.curves.size(), 1u);
    EXPECT_EQ(f.curves[0].values, std::vector<double>{1.0});
}

TEST(LasHeaderLine, FirstDotFirstBlankLastColon) {
    const std::string curves =
        " TIME.S                 : elapsed time\n"
        " GYRO.DEG/H  12:34 56  : gyro rate along x\n";  // the value holds a colon too
    const std::string text =
        las(curves, "1 2\n2 3\n") + "";  // parameters go in a section of their own below
    const LasFile f = parse(text.substr(0, text.find("~A")) +
                            "~P\n"
                            " TIML.hh:mm 23:15 23-JAN-2001: Time Logger: At Bottom\n"
                            " COMP.  A.B. COMPANY, INC.  : company\n"
                            " PHI .  0.25 : porosity\n"
                            " ELEV.M 12.5:\n"
                            " NOTE.  no colon here\n"
                            " Cond..MS/M  7 : conductivity\n"
                            "~A\n1 2\n2 3\n");
    const LasHeaderItem* gyro = f.curveSection.find("GYRO");
    ASSERT_NE(gyro, nullptr);
    EXPECT_EQ(gyro->unit, "DEG/H");
    EXPECT_EQ(gyro->value, "12:34 56");  // the last colon divides
    EXPECT_EQ(gyro->description, "gyro rate along x");
    EXPECT_EQ(gyro->line, 11u);
    const LasSection& p = f.parameterSection;
    ASSERT_NE(p.find("TIML"), nullptr);
    EXPECT_EQ(p.find("TIML")->unit, "hh:mm");  // up to the first blank after the dot
    EXPECT_EQ(p.find("TIML")->value, "23:15 23-JAN-2001: Time Logger");
    EXPECT_EQ(p.find("TIML")->description, "At Bottom");
    EXPECT_EQ(p.find("COMP")->unit, "");  // a blank right after the dot: no unit
    EXPECT_EQ(p.find("COMP")->value, "A.B. COMPANY, INC.");
    EXPECT_EQ(p.find("PHI")->unit, "");
    EXPECT_EQ(p.find("PHI")->value, "0.25");
    EXPECT_EQ(p.find("ELEV")->value, "12.5");
    EXPECT_EQ(p.find("ELEV")->description, "");
    EXPECT_EQ(p.find("NOTE")->value, "no colon here");
    ASSERT_NE(p.find("Cond."), nullptr);  // lasio's mending of "..": the mnemonic keeps its dot
    EXPECT_EQ(p.find("Cond.")->unit, "MS/M");
}

TEST(LasHeaderLine, BracketedUnitsAndEmptyMnemonic) {
    const LasFile f = parse(las(" TIME.[S] : time\n .DEG/H : unnamed\n", "1 2\n2 3\n"));
    EXPECT_EQ(f.curves[0].info.unit, "S");
    EXPECT_EQ(f.curves[1].info.mnemonic, "UNKNOWN");
    EXPECT_EQ(f.curves[1].info.unit, "DEG/H");
}

TEST(LasData, UnwrappedValuesPerCurve) {
    const LasFile f = parse(las(kTwoCurves, "1.0  10.5\n2.0\t-0.25\n"));
    EXPECT_EQ(f.version, "2.0");
    EXPECT_FALSE(f.wrapped);
    ASSERT_EQ(f.curves.size(), 2u);
    EXPECT_EQ(f.curves[0].info.mnemonic, "TIME");
    EXPECT_EQ(f.curves[1].info.unit, "DEG/H");
    EXPECT_EQ(f.curves[0].values, (std::vector<double>{1.0, 2.0}));
    EXPECT_EQ(f.curves[1].values, (std::vector<double>{10.5, -0.25}));
    EXPECT_EQ(f.rowCount(), 2u);
    EXPECT_EQ(f.wellNumber("STRT"), 1.0);
    EXPECT_EQ(f.nullValue, -999.25);
    EXPECT_TRUE(f.warnings.empty());
    ASSERT_NE(f.curve("gyro"), nullptr);  // case-insensitive look-up
}

TEST(LasData, WrappedRecordsSpanLines) {
    const std::string curves = " TIME.S :\n A.G :\n B.G :\n C.G :\n D.G :\n";
    const std::string data =
        "1.0\n"
        "  0.1 0.2\n"
        "  0.3 0.4\n"
        "2.0\n"
        "  1.1 1.2 1.3\n"
        "  1.4\n";
    const LasFile f = parse(las(curves, data, "YES"));
    EXPECT_TRUE(f.wrapped);
    ASSERT_EQ(f.rowCount(), 2u);
    EXPECT_EQ(f.curves[0].values, (std::vector<double>{1.0, 2.0}));
    EXPECT_EQ(f.curves[4].values, (std::vector<double>{0.4, 1.4}));
}

// A wrapped record too long is refused; one cut short by the end of the file is its last record,
// dropped with a warning naming the line it starts on.
TEST(LasData, WrappedRecordTooLongOrIncompleteNamesItsLine) {
    const std::string curves = " TIME.S :\n A.G :\n B.G :\n";  // ~A on line 13, data from 14
    EXPECT_EQ(inputErrorLineOf([&] { parse(las(curves, "1.0\n 0.1 0.2 0.3\n", "YES")); }), 15);
    const LasFile f = parse(las(curves, "1.0\n 0.1 0.2\n2.0\n", "YES"));
    EXPECT_EQ(f.rowCount(), 1u);
    const Warning* cut = warningOf(f, WarningKind::LastRowCut);
    ASSERT_NE(cut, nullptr);
    EXPECT_EQ(cut->line, 16u);
    EXPECT_EQ(cut->text, "the last row has 1 of 3 values (the file ends inside it); dropped");
}

TEST(LasData, NullComparedNumerically) {
    const LasFile f = parse(las(kTwoCurves, "1 -999.2500\n2 -999.25\n3 -999.250001\n4 -999.3\n"));
    EXPECT_TRUE(std::isnan(f.curves[1].values[0]));
    EXPECT_TRUE(std::isnan(f.curves[1].values[1]));
    EXPECT_EQ(f.curves[1].values[2], -999.250001);
    EXPECT_EQ(f.curves[1].values[3], -999.3);
}

TEST(LasData, NullDeclaredWithOtherDigits) {
    const LasFile f = parse(las(kTwoCurves, "1 -9999\n2 -9999.000\n3 5\n", "NO", "3", "-9999.0"));
    EXPECT_TRUE(std::isnan(f.curves[1].values[0]));
    EXPECT_TRUE(std::isnan(f.curves[1].values[1]));
    EXPECT_EQ(f.curves[1].values[2], 5.0);
}

TEST(LasData, CommonNullVariantsAreMissing) {
    for (const std::string token : {"(null)", "-", "--", "NaN", "nan", "#N/A", "1.#INF", "-1.#INF",
                                    "-1.#IND0000", "ERR", "INF", "-INF", "null"}) {
        const LasFile f = parse(las(kTwoCurves, "1 " + token + "\n2 7\n"));
        EXPECT_TRUE(std::isnan(f.curves[1].values[0])) << token;
        EXPECT_EQ(f.curves[1].values[1], 7.0) << token;
    }
}

TEST(LasData, CommaDecimalMarksDetected) {
    const LasFile f = parse(las(kTwoCurves, "1,0 10,5\n2,0 -0,25\n") + "");
    EXPECT_EQ(f.decimalMark, ',');
    EXPECT_EQ(f.curves[0].values, (std::vector<double>{1.0, 2.0}));
    EXPECT_EQ(f.curves[1].values, (std::vector<double>{10.5, -0.25}));
}

TEST(LasData, CommaDecimalMarksByOption) {
    LasReadOptions point;
    point.decimalMark = LasReadOptions::DecimalMark::Point;
    const std::string text = las(kTwoCurves, "1 10,5\n");
    const std::string msg = inputErrorOf([&] { parse(text, point); });
    EXPECT_EQ(msg, "t.las:13: curve 'GYRO': '10,5' is not a number");
    LasReadOptions comma;
    comma.decimalMark = LasReadOptions::DecimalMark::Comma;
    EXPECT_EQ(parse(text, comma).curves[1].values[0], 10.5);
}

TEST(LasData, PointDecimalsWithCommaDelimitersAreNotDecimalCommas) {
    const LasFile f = parse(las(kTwoCurves, "1.0, 10.5\n2.0, 11.5\n"));
    EXPECT_EQ(f.decimalMark, '.');
    EXPECT_EQ(f.curves[1].values, (std::vector<double>{10.5, 11.5}));
}

TEST(LasData, TabDelimited) {
    const LasFile f = parse(las(kTwoCurves, "1.0\t10.5\t\n\t2.0\t11.5\n"));
    EXPECT_EQ(f.curves[1].values, (std::vector<double>{10.5, 11.5}));
}

TEST(LasData, CommentAndBlankLinesInData) {
    const LasFile f = parse(las(kTwoCurves, "# a comment\n1 2\n\n   \n2 3\n"));
    EXPECT_EQ(f.rowCount(), 2u);
}

TEST(LasData, RunOnNumbersMendedWithAWarning) {
    const LasFile f = parse(las(kTwoCurves + " C.G :\n", "1 7.330-19508.961\n2 7.020101130.188\n"));
    EXPECT_EQ(f.curves[1].values[0], 7.330);
    EXPECT_EQ(f.curves[2].values[0], -19508.961);
    EXPECT_TRUE(std::isnan(f.curves[1].values[1]));
    EXPECT_TRUE(std::isnan(f.curves[2].values[1]));
    EXPECT_GE(f.warnings.size(), 2u);
}

TEST(LasLines, CrLfAndLoneCr) {
    std::string text = las(kTwoCurves, "1 10\n2 20\n");
    std::string crlf;
    std::string cr;
    for (char c : text) {
        crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
        cr += c == '\n' ? '\r' : c;
    }
    for (const std::string& t : {crlf, cr}) {
        const LasFile f = parse(t);
        EXPECT_EQ(f.curves[1].values, (std::vector<double>{10.0, 20.0}));
        EXPECT_EQ(f.curves[1].info.unit, "DEG/H");
        EXPECT_EQ(f.curves[1].info.description, "gyro rate");
    }
    std::string bad = las(kTwoCurves, "1 10\n2 x\n");
    std::replace(bad.begin(), bad.end(), '\n', '\r');
    EXPECT_EQ(inputErrorLineOf([&] { parse(bad); }), 14);
}

// --- Encodings ------------------------------------------------------------------------------

std::string utf16(const std::string& utf8, bool littleEndian, bool bom) {
    std::string out;
    const auto put = [&](unsigned unit) {
        const char hi = static_cast<char>(unit >> 8);
        const char lo = static_cast<char>(unit & 0xFF);
        out += littleEndian ? std::string{lo, hi} : std::string{hi, lo};
    };
    if (bom)
        put(0xFEFF);
    for (std::size_t i = 0; i < utf8.size();) {  // BMP only: one to three bytes
        const auto b = static_cast<unsigned char>(utf8[i]);
        unsigned cp = b;
        std::size_t len = 1;
        if (b >= 0xE0) {
            cp = b & 0x0Fu;
            len = 3;
        } else if (b >= 0xC0) {
            cp = b & 0x1Fu;
            len = 2;
        }
        for (std::size_t k = 1; k < len; ++k)
            cp = (cp << 6) | (static_cast<unsigned char>(utf8[i + k]) & 0x3Fu);
        put(cp);
        i += len;
    }
    return out;
}

const std::string kCyrillicCurves = " TIME.S : время\n DEPT.метр : глубина\n";

TEST(LasEncoding, Utf8WithAndWithoutBom) {
    const std::string text = las(kCyrillicCurves, "1 10\n");
    for (const std::string& t : {text, "\xEF\xBB\xBF" + text}) {
        const LasFile f = parse(t);
        EXPECT_EQ(f.encoding, "UTF-8");
        EXPECT_EQ(f.versionSection.title, "VERSION INFORMATION");
        EXPECT_EQ(f.curves[1].info.unit, "метр");
    }
}

TEST(LasEncoding, Utf16BothOrdersWithAndWithoutBom) {
    const std::string text = las(kCyrillicCurves, "1 10\n2 -999.25\n");
    for (bool le : {true, false}) {
        for (bool bom : {true, false}) {
            const LasFile f = parse(utf16(text, le, bom));
            EXPECT_EQ(f.encoding, le ? "UTF-16LE" : "UTF-16BE") << le << bom;
            EXPECT_EQ(f.curves[1].info.unit, "метр");
            EXPECT_EQ(f.curves[1].info.description, "глубина");
            EXPECT_EQ(f.curves[1].values[0], 10.0);
            EXPECT_TRUE(std::isnan(f.curves[1].values[1]));
        }
    }
}

TEST(LasEncoding, Cp1251CyrillicDetected) {
    // "DEPT.метр : глубина" in Windows-1251 bytes
    const std::string curves =
        " TIME.S : \xE2\xF0\xE5\xEC\xFF\n DEPT.\xEC\xE5\xF2\xF0 : \xE3\xEB\xF3\xE1\xE8\xED\xE0\n";
    const LasFile f = parse(las(curves, "1 10\n"));
    EXPECT_EQ(f.encoding, "CP1251");
    EXPECT_EQ(f.curves[0].info.description, "время");
    EXPECT_EQ(f.curves[1].info.unit, "метр");
    EXPECT_EQ(f.curves[1].info.description, "глубина");
}

TEST(LasEncoding, Koi8rAndCp866DetectedOrNamed) {
    // "метр : глубина" in KOI8-R and in cp866
    const std::string koi8 = " TIME.S :\n DEPT.\xCD\xC5\xD4\xD2 : \xC7\xCC\xD5\xC2\xC9\xCE\xC1\n";
    const std::string cp866 = " TIME.S :\n DEPT.\xAC\xA5\xE2\xE0 : \xA3\xAB\xE3\xA1\xA8\xAD\xA0\n";
    EXPECT_EQ(parse(las(koi8, "1 10\n")).curves[1].info.description, "глубина");
    EXPECT_EQ(parse(las(cp866, "1 10\n")).curves[1].info.unit, "метр");
    LasReadOptions named;
    named.encoding = "koi8-r";
    EXPECT_EQ(parse(las(koi8, "1 10\n"), named).curves[1].info.unit, "метр");
}

TEST(LasEncoding, WesternSingleByteDetected) {
    const std::string curves = " TIME.S : dur\xE9\x65\n TEMP.\xB0\x43 : temp\xE9rature\n";
    const LasFile f = parse(las(curves, "1 10\n"));
    EXPECT_EQ(f.encoding, "CP1252");
    EXPECT_EQ(f.curves[1].info.unit, "°C");
    EXPECT_EQ(f.curves[1].info.description, "température");
}

TEST(LasEncoding, UnknownEncodingNameRefused) {
    LasReadOptions bad;
    bad.encoding = "NO-SUCH-ENCODING";
    const std::string msg = inputErrorOf([&] { parse(las(kTwoCurves, "1 2\n"), bad); });
    EXPECT_NE(msg.find("NO-SUCH-ENCODING"), std::string::npos) << msg;
}

TEST(TextEncoding, ValidUtf8) {
    EXPECT_TRUE(isValidUtf8("plain ascii"));
    EXPECT_TRUE(isValidUtf8("метр °"));
    EXPECT_FALSE(isValidUtf8("\xEC\xE5\xF2\xF0"));
    EXPECT_FALSE(isValidUtf8("\xC0\xAF"));      // overlong
    EXPECT_FALSE(isValidUtf8("\xED\xA0\x80"));  // surrogate
    EXPECT_FALSE(isValidUtf8("\xE2\x82"));      // truncated
}

// --- Mnemonics, warnings, errors --------------------------------------------------------------

TEST(LasMnemonics, DuplicatesKeptApart) {
    const std::string curves = " DEPT.M :\n GR.GAPI : one\n gr.GAPI : two\n GR.GAPI : three\n";
    const LasFile f = parse(las(curves, "1 10 20 30\n"));
    ASSERT_EQ(f.curves.size(), 4u);
    EXPECT_EQ(f.curves[1].info.mnemonic, "GR");
    EXPECT_EQ(f.curves[2].info.mnemonic, "gr:2");
    EXPECT_EQ(f.curves[2].info.originalMnemonic, "gr");
    EXPECT_EQ(f.curves[3].info.mnemonic, "GR:3");
    ASSERT_NE(f.curve("GR:2"), nullptr);
    EXPECT_EQ(f.curve("GR:2")->values[0], 20.0);
    EXPECT_EQ(f.curve("GR")->values[0], 10.0);
    EXPECT_FALSE(f.warnings.empty());
}

TEST(LasWarnings, WrongStopIsAWarning) {
    const LasFile f = parse(las(kTwoCurves, "1 10\n2 20\n", "NO", "9.0"));
    ASSERT_EQ(f.warnings.size(), 1u);
    EXPECT_EQ(f.warnings[0].line, 6u);
    EXPECT_NE(f.warnings[0].text.find("STOP"), std::string::npos);
}

// Too many values anywhere, too few in a row another row follows: refused. Too few in the last
// row (the file ends inside it, with or without a line end; comment lines after it change
// nothing): dropped with a warning.
TEST(LasErrors, RowWithWrongCountNamesFileAndLine) {
    EXPECT_EQ(inputErrorOf([&] { parse(las(kTwoCurves, "1 10\n2 20 30\n")); }),
              "t.las:14: expected 2 values (one per curve), found 3");
    EXPECT_EQ(inputErrorOf([&] { parse(las(kTwoCurves, "1 10\n\n3\n4 40\n")); }),
              "t.las:15: expected 2 values (one per curve), found 1");
    for (const char* tail : {"3\n", "3", "3\n# the end\n\n"}) {
        const LasFile f = parse(las(kTwoCurves, std::string("1 10\n\n") + tail));
        EXPECT_EQ(f.rowCount(), 1u) << tail;
        const Warning* cut = warningOf(f, WarningKind::LastRowCut);
        ASSERT_NE(cut, nullptr) << tail;
        EXPECT_EQ(cut->line, 15u);
        EXPECT_EQ(cut->file, "t.las");
    }
}

// A well-formed number beyond a double (1e400) is read as missing with a warning naming its line,
// on the fast path's rows and the general path's alike; the words INF and -INFINITY are NULLs.
TEST(LasWarnings, ANumberBeyondADoubleIsMissingWithItsLine) {
    const LasFile f = parse(las(kTwoCurves, "1 10\n2 1e400\n3 -1E+999\n4 inf\n5 -INFINITY\n"));
    ASSERT_EQ(f.rowCount(), 5u);
    for (std::size_t i = 1; i < 5; ++i)
        EXPECT_TRUE(std::isnan(f.curves[1].values[i])) << i;
    std::vector<std::size_t> lines;
    for (const Warning& w : f.warnings)
        if (w.kind == WarningKind::NumberOverflow)
            lines.push_back(w.line);
    EXPECT_EQ(lines, (std::vector<std::size_t>{14, 15}));
    EXPECT_EQ(f.warnings.front().text,
              "curve 'GYRO': '1e400' is beyond the range of a double; read as missing");
}

TEST(LasErrors, NumberThatDoesNotParse) {
    EXPECT_EQ(inputErrorOf([&] { parse(las(kTwoCurves, "1 10\n2 1.2.x\n")); }),
              "t.las:14: curve 'GYRO': '1.2.x' is not a number");
    EXPECT_EQ(inputErrorOf([&] { parse(las(kTwoCurves, "1 ********\n")); }),
              "t.las:13: curve 'GYRO': '********' is not a number");
}

TEST(LasErrors, MissingSections) {
    const std::string full = las(kTwoCurves, "1 2\n");
    const std::string noData = full.substr(0, full.find("~A"));
    EXPECT_EQ(inputErrorOf([&] { parse(noData); }), "t.las: missing ~A (data) section");
    const std::string noCurves = full.substr(0, full.find("~CURVE")) + "~A\n1 2\n";
    EXPECT_EQ(inputErrorOf([&] { parse(noCurves); }),
              "t.las: missing ~C (curve information) section");
    EXPECT_EQ(inputErrorOf([&] { parse(full.substr(0, full.find("~CURVE")) + "~C\n~A\n1\n"); }),
              "t.las:9: the ~C section lists no curves");
}

TEST(LasErrors, NotALasFile) {
    EXPECT_EQ(inputErrorOf([&] { parse("  100.0, 0.63, 302.19\n  200.0, 0.5, 284.62\n"); }),
              "t.las:1: not a LAS file: text before the first '~' section (a LAS file begins "
              "with ~VERSION)");
    EXPECT_EQ(inputErrorOf([&] { parse(""); }), "t.las: the file is empty");
    EXPECT_EQ(inputErrorOf([&] { parse("\n\n# only comments\n"); }),
              "t.las:1: not a LAS file: no '~' section (a LAS file begins with ~VERSION)");
    EXPECT_EQ(inputErrorOf([&] { readLas("/nonexistent/x.las"); }),
              "/nonexistent/x.las: cannot open the file");
}

TEST(LasVersions, Las12AndLas3FirstDataSet) {
    const std::string las3 =
        "~Version\n VERS. 3.0 :\n WRAP. NO :\n DLM . COMMA :\n~Well\n NULL. -999.25 :\n"
        "~Log_Parameter\n BS .MM 200 : bit size\n"
        "~Log_Definition\n DEPT.M : depth {F}\n LITH. : lithology {S}\n GR.GAPI : gamma {F}\n"
        "~Log_Data | Log_Definition\n1670.0,DOLOMITE WI/VUGS,-999.25\n1669.5,LIME STONE,45.5\n"
        "~Core_Definition\n CORT.M : top\n~Core_Data | Core_Definition\n1,2\n";
    const LasFile f = parse(las3);
    EXPECT_EQ(f.version, "3.0");
    ASSERT_EQ(f.curves.size(), 3u);
    EXPECT_EQ(f.curves[1].text, (std::vector<std::string>{"DOLOMITE WI/VUGS", "LIME STONE"}));
    EXPECT_TRUE(std::isnan(f.curves[2].values[0]));
    EXPECT_EQ(f.curves[2].values[1], 45.5);
    EXPECT_EQ(f.parameterNumber("BS"), 200.0);
    EXPECT_EQ(f.extraSections.size(), 2u);  // the Core set, kept as text
}

// --- The conformance corpus -----------------------------------------------------------------

#ifdef APSIDA_SHARED_DIR
const std::filesystem::path kCorpus =
    std::filesystem::path(APSIDA_SHARED_DIR) / "reference" / "las-corpus";
#else
const std::filesystem::path kCorpus;
#endif

bool corpusPresent() {
    return !kCorpus.empty() && std::filesystem::is_directory(kCorpus);
}

std::vector<std::string> corpusFiles() {
    std::vector<std::string> files;
    if (!corpusPresent())
        return files;
    for (const auto& e : std::filesystem::recursive_directory_iterator(kCorpus)) {
        if (e.is_regular_file())
            files.push_back(e.path().lexically_relative(kCorpus).generic_string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

/// EXPECTED.md, "Must be read".
bool mustBeRead(const std::string& rel) {
    static const std::set<std::string> kNamed{"3.0/sample_3.0.las",
                                              "3.0/sample_3.0_tab_dlm.las",
                                              "sample.las",
                                              "sample_2.1.las",
                                              "sample_rev.las",
                                              "sample_TVD.las",
                                              "sample_null.las",
                                              "sample_bracketed_units.las",
                                              "sample_cyrillic_depth_unit.las",
                                              "6038187_v1.2.las",
                                              "6038187_v1.2_short.las",
                                              "1001178549.las",
                                              "UWI_API_leading_zero.las",
                                              "alog.las",
                                              "single_step_20.las",
                                              "mnemonic_good.las",
                                              "mnemonic_case.las",
                                              "mnemonic_duplicate.las",
                                              "mnemonic_duplicate2.las",
                                              "comma_decimal_mark.las",
                                              "blank_line_start.las",
                                              "skip_data_section_comments.las",
                                              "emptyparam.las",
                                              "colon_pick_start.las",
                                              "colon_pick_end.las"};
    if (kNamed.count(rel) > 0 || rel.starts_with("1.2/") || rel.starts_with("2.0/"))
        return rel.ends_with(".las");
    for (const char* prefix : {"autodepthindex_", "encodings_", "null_policy_"}) {
        if (rel.starts_with(prefix) && rel.ends_with(".las"))
            return true;
    }
    return false;
}

std::string readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The file's own text, read without the reader: the curve lines of ~C and the tokens of the
/// first data set (split at blanks, and at commas for LAS 3.0's DLM COMMA).
struct RawView {
    std::size_t curveLines = 0;
    std::vector<std::string> tokens;
};

RawView rawView(const std::string& utf8, bool commas) {
    RawView view;
    std::istringstream in(utf8);
    std::string line;
    char section = 0;
    bool dataDone = false;
    while (std::getline(in, line)) {
        const std::string_view t = trim(line);
        if (t.starts_with("~")) {
            if (section == 'A')
                dataDone = true;
            const std::string title = t.size() > 1 ? std::string(t.substr(1)) : "";
            section = static_cast<char>(std::toupper(static_cast<unsigned char>(title[0])));
            if (title.starts_with("Log_Definition"))
                section = 'C';
            else if (title.starts_with("Log_Data"))
                section = 'A';
            else if (title.find("_Def") != std::string::npos ||
                     title.find("_Data") != std::string::npos)
                section = 'X';
            continue;
        }
        if (t.empty() || t.starts_with("#"))
            continue;
        if (section == 'C' && !dataDone)
            ++view.curveLines;
        if (section == 'A' && !dataDone) {
            std::string cells(t);
            if (commas)
                std::replace(cells.begin(), cells.end(), ',', ' ');
            std::istringstream tokens(cells);
            for (std::string token; tokens >> token;)
                view.tokens.push_back(token);
        }
    }
    return view;
}

void expectValueIs(double actual, const std::string& token, double null, const std::string& what) {
    std::string t = token;
    const auto v = parseDouble(t);
    if (!v || *v == null) {
        EXPECT_TRUE(std::isnan(actual)) << what << ": '" << token << "' should read as missing";
        return;
    }
    EXPECT_DOUBLE_EQ(actual, *v) << what << ": '" << token << "'";
}

/// STRT, STOP, NULL and the curve count of some files, written from their headers by hand.
struct HeaderFacts {
    double strt;
    double stop;
    double null;
    std::size_t curves;
    std::size_t rows;
};
const std::map<std::string, HeaderFacts> kFacts{
    {"2.0/sample_2.0.las", {1670.0, 1669.75, -999.25, 8, 3}},
    {"2.0/sample_2.0_wrapped.las", {910.0, 909.5, -999.25, 36, 2}},
    {"2.0/sample_2.0_wrong_stop_value.las", {1670.0, 1660.0, -999.25, 8, 3}},
    {"1.2/sample_wrapped.las", {910.0, 909.5, -999.25, 36, 5}},
    {"sample_cyrillic_depth_unit.las", {1670.0, 1660.0, -999.25, 8, 3}},
    {"encodings_utf16be.las", {1670.0, 1660.0, -999.25, 8, 3}},
    {"encodings_utf16lebom.las", {1670.0, 1660.0, -999.25, 8, 3}},
    {"comma_decimal_mark.las", {1670.0, 1660.0, -999.25, 8, 3}},
    {"null_policy_-999.25.las", {1670.0, 1660.0, -999.25, 8, 3}},
    {"3.0/sample_3.0.las", {1670.0, 1669.75, -999.25, 15, 3}},
    {"mnemonic_duplicate.las", {1670.0, 1660.0, -999.25, 8, 3}},
};

void checkAgainstFile(const std::string& rel, const LasFile& f) {
    SCOPED_TRACE(rel);
    ASSERT_FALSE(f.curves.empty());
    for (const LasCurve& c : f.curves)
        EXPECT_EQ(c.values.size(), f.rowCount()) << c.info.mnemonic;
    const std::string utf8 = decodeToUtf8(readBytes(kCorpus / rel)).utf8;
    const bool las3 = f.version.starts_with("3");
    const RawView raw = rawView(utf8, las3);
    EXPECT_EQ(f.curves.size(), raw.curveLines);
    const std::size_t n = f.curves.size();
    ASSERT_GT(f.rowCount(), 0u);
    if (!las3 && raw.tokens.size() == n * f.rowCount()) {  // no run-on numbers mended
        const double null = f.nullValue;
        const LasCurve& first = f.curves.front();
        const LasCurve& last = f.curves.back();
        expectValueIs(first.values.front(), raw.tokens.front(), null, "first curve, first row");
        expectValueIs(last.values.front(), raw.tokens[n - 1], null, "last curve, first row");
        expectValueIs(first.values.back(), raw.tokens[raw.tokens.size() - n], null,
                      "first curve, last row");
        expectValueIs(last.values.back(), raw.tokens.back(), null, "last curve, last row");
    }
    if (auto it = kFacts.find(rel); it != kFacts.end()) {
        EXPECT_EQ(f.wellNumber("STRT"), it->second.strt);
        EXPECT_EQ(f.wellNumber("STOP"), it->second.stop);
        EXPECT_EQ(f.nullValue, it->second.null);
        EXPECT_EQ(f.curves.size(), it->second.curves);
        EXPECT_EQ(f.rowCount(), it->second.rows);
    }
}

class LasCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(LasCorpus, ReadOrRefusedAsExpected) {
    if (!corpusPresent())
        GTEST_SKIP() << "no " << kCorpus;
    const std::string rel = GetParam();
    const auto start = std::chrono::steady_clock::now();
    std::optional<LasFile> file;
    std::string error;
    try {
        file = readLas((kCorpus / rel).string());
    } catch (const InputError& e) {
        error = e.what();
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 10.0) << rel;
    if (rel == "not_a_las_file.las") {
        EXPECT_NE(error.find("not a LAS file"), std::string::npos) << error;
        return;
    }
    if (mustBeRead(rel)) {
        ASSERT_TRUE(file.has_value()) << error;
        checkAgainstFile(rel, *file);
        return;
    }
    if (!file) {  // refused: with the file's name and a reason
        EXPECT_EQ(error.rfind((kCorpus / rel).string() + ":", 0), 0u) << error;
        return;
    }
    for (const LasCurve& c : file->curves)
        EXPECT_EQ(c.values.size(), file->rowCount()) << rel << " " << c.info.mnemonic;
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
    std::string name = info.param;
    for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c)))
            c = '_';
    }
    return name;
}

INSTANTIATE_TEST_SUITE_P(Files, LasCorpus, ::testing::ValuesIn(corpusFiles()), testName);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(LasCorpus);

TEST(LasCorpusAll, EveryFileReadOrRefusedAndTheCountsOfEXPECTED) {
    if (!corpusPresent())
        GTEST_SKIP() << "no " << kCorpus;
    std::size_t read = 0;
    std::vector<std::string> refused;
    for (const std::string& rel : corpusFiles()) {
        if (!rel.ends_with(".las"))
            continue;
        try {
            (void)readLas((kCorpus / rel).string());
            ++read;
        } catch (const InputError&) {
            refused.push_back(rel);
        }
    }
    for (const std::string& rel : refused)
        EXPECT_FALSE(mustBeRead(rel)) << rel << " must be read";
    EXPECT_NE(std::find(refused.begin(), refused.end(), "not_a_las_file.las"), refused.end());
    EXPECT_GE(read, 90u);
    RecordProperty("read", static_cast<int>(read));
    RecordProperty("refused", static_cast<int>(refused.size()));
}

TEST(LasCorpusValues, SpecificFiles) {
    if (!corpusPresent())
        GTEST_SKIP() << "no " << kCorpus;
    const auto read = [](const std::string& rel) { return readLas((kCorpus / rel).string()); };
    const LasFile cyr = read("sample_cyrillic_depth_unit.las");
    EXPECT_EQ(cyr.curves[0].info.unit, "метер");
    EXPECT_EQ(cyr.curves[1].info.unit, "US/м");
    const LasFile comma = read("comma_decimal_mark.las");
    EXPECT_EQ(comma.decimalMark, ',');
    EXPECT_DOUBLE_EQ(comma.curve("SFLU")->values[1], 123.42);
    EXPECT_DOUBLE_EQ(*comma.parameterNumber("MDEN"), 2710.1);
    const LasFile dup = read("mnemonic_duplicate.las");
    EXPECT_EQ(dup.curves[4].info.mnemonic, "SFLU");
    EXPECT_EQ(dup.curves[5].info.mnemonic, "SFLU:2");
    EXPECT_DOUBLE_EQ(dup.curve("SFLU:2")->values[0], 125.45);
    const LasFile stop = read("2.0/sample_2.0_wrong_stop_value.las");
    EXPECT_FALSE(stop.warnings.empty());
    const LasFile start = read("colon_pick_start.las");
    EXPECT_EQ(start.parameterSection.find("TCS")->unit, "hh:mm");
    EXPECT_EQ(start.parameterSection.find("TCS")->value, "21:30 23-JAN-2001");
    EXPECT_EQ(start.parameterSection.find("TCS")->description, "Time Circ. Stopped");
    for (const char* rel : {"null_policy_(null).las", "null_policy_ERR.las",
                            "null_policy_dashes.las", "null_policy_-999.25.las"}) {
        const LasFile f = read(rel);
        std::size_t missing = 0;
        for (const LasCurve& c : f.curves)
            missing += static_cast<std::size_t>(std::count_if(
                c.values.begin(), c.values.end(), [](double v) { return std::isnan(v); }));
        EXPECT_GE(missing, 2u) << rel;
    }
    const LasFile utf8 = read("encodings_utf8.las");
    for (const char* rel :
         {"encodings_utf16le.las", "encodings_utf16be.las", "encodings_utf16lebom.las",
          "encodings_utf16bebom.las", "encodings_utf8wbom.las"}) {
        const LasFile f = read(rel);
        ASSERT_EQ(f.curves.size(), utf8.curves.size()) << rel;
        EXPECT_EQ(f.curves[2].values, utf8.curves[2].values) << rel;
    }
    EXPECT_EQ(read("encodings_utf16le.las").curves[2].info.mnemonic, "ºᶟᵌᴬń");
    const LasFile wrapped = read("2.0/sample_2.0_wrapped.las");
    EXPECT_TRUE(wrapped.wrapped);
    EXPECT_TRUE(std::isnan(wrapped.curves[1].values[0]));  // -999.2500 on line 61
    EXPECT_DOUBLE_EQ(wrapped.curves[2].values[0], 2692.7075);
    EXPECT_DOUBLE_EQ(wrapped.curves[0].values[1], 909.875);  // line 66
}

}  // namespace
}  // namespace apsida::io
