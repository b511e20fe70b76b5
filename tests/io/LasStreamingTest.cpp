// readLas streams the ~A section in pieces; the pieces' size must change nothing. Every file of
// tests/data/rawlog and of the LAS corpus (shared/reference/las-corpus) read in pieces of a few
// bytes gives what parseLas gives on the whole file: the same curves, values, rows' lines and
// errors.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "io/InputError.h"
#include "io/LasReader.h"
#include "io/RawLogReader.h"
#include "tests/bench/SyntheticRawLog.h"

namespace apsida::io {
namespace {

namespace fs = std::filesystem;

std::string bytesOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The file read or the error's text.
template <class F>
std::pair<std::optional<LasFile>, std::string> attempt(F&& f) {
    try {
        return {f(), {}};
    } catch (const InputError& e) {
        return {std::nullopt, e.what()};
    }
}

/// The same file, the same values, rows' lines, warnings (kind and line) and errors.
void expectSame(const std::pair<std::optional<LasFile>, std::string>& whole,
                const std::pair<std::optional<LasFile>, std::string>& streamed,
                const std::string& what) {
    ASSERT_EQ(whole.first.has_value(), streamed.first.has_value())
        << what << ": " << whole.second << streamed.second;
    if (!whole.first) {
        EXPECT_EQ(whole.second, streamed.second) << what;
        return;
    }
    const LasFile& a = *whole.first;
    const LasFile& b = *streamed.first;
    ASSERT_EQ(a.curves.size(), b.curves.size()) << what;
    EXPECT_EQ(a.decimalMark, b.decimalMark) << what;
    for (std::size_t k = 0; k < a.curves.size(); ++k) {
        const auto& x = a.curves[k].values;
        const auto& y = b.curves[k].values;
        ASSERT_EQ(x.size(), y.size()) << what << " " << a.curves[k].info.mnemonic;
        for (std::size_t i = 0; i < x.size(); ++i) {
            ASSERT_TRUE(x[i] == y[i] || (std::isnan(x[i]) && std::isnan(y[i])))
                << what << " row " << i << ": " << x[i] << " " << y[i];
        }
    }
    for (std::size_t i = 0; i < a.rowCount(); ++i)
        ASSERT_EQ(a.rowLines.lineOf(i), b.rowLines.lineOf(i)) << what << " row " << i;
    ASSERT_EQ(a.warnings.size(), b.warnings.size()) << what;
    for (std::size_t i = 0; i < a.warnings.size(); ++i) {
        EXPECT_EQ(a.warnings[i].kind, b.warnings[i].kind) << what << " warning " << i;
        EXPECT_EQ(a.warnings[i].line, b.warnings[i].line) << what << " warning " << i;
    }
    EXPECT_EQ(a.otherSection.text, b.otherSection.text) << what;
    EXPECT_EQ(a.extraSections.size(), b.extraSections.size()) << what;
}

void expectSameRead(const fs::path& p, std::size_t chunk) {
    const std::string path = p.string();
    const std::string bytes = bytesOf(p);
    // parseLas detects a decimal comma from all the data, a stream from its first MiB: with a
    // comma in the file the pieces are made small but the detection window kept.
    const std::size_t detect = bytes.find(',') == std::string::npos ? chunk : std::size_t{1} << 20;
    const auto whole = attempt([&] { return parseLas(bytes, path); });
    expectSame(whole, attempt([&] { return readLasChunked(path, {}, chunk, detect); }),
               path + " chunk " + std::to_string(chunk));
}

std::vector<fs::path> files() {
    std::vector<fs::path> out;
    const fs::path raw = fs::path(APSIDA_TEST_DATA_DIR) / "rawlog";
    for (const auto& e : fs::recursive_directory_iterator(raw)) {
        if (e.is_regular_file() && e.path().extension() == ".las")
            out.push_back(e.path());
    }
    const fs::path corpus = fs::path(APSIDA_SHARED_DIR) / "reference" / "las-corpus";
    if (fs::is_directory(corpus)) {
        for (const auto& e : fs::recursive_directory_iterator(corpus)) {
            if (e.is_regular_file() && e.path().extension() == ".las" && e.file_size() < 200'000)
                out.push_back(e.path());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

TEST(LasStreaming, PiecesOfAnySizeReadAsTheWholeFile) {
    const auto all = files();
    ASSERT_GT(all.size(), 30u);
    for (const fs::path& p : all) {
        for (std::size_t chunk : {1, 7, 4096})
            expectSameRead(p, chunk);
    }
}

// The data cut into parts read by threads of their own (readLasChunked's partBytes, maxParts):
// wherever the parts' boundaries fall — inside a number, on a line end, between CR and LF — the
// file reads as the whole-file parser reads it, its rows that are not plain (comments, blank
// lines, NULL words, run-on numbers, a short last row, a section after the data, a lone CR, a
// bad value and its line) included.
TEST(LasStreaming, PartsReadByThreadsReadAsTheWholeFile) {
    const auto all = files();
    for (const fs::path& p : all) {
        const std::string path = p.string();
        const std::string bytes = bytesOf(p);
        const std::size_t detect = bytes.find(',') == std::string::npos ? 64 : std::size_t{1} << 20;
        const auto whole = attempt([&] { return parseLas(bytes, path); });
        for (std::size_t parts : {2, 3, 5}) {
            for (std::size_t partBytes : {1, 97}) {
                expectSame(
                    whole,
                    attempt([&] { return readLasChunked(path, {}, 61, detect, partBytes, parts); }),
                    path + " parts " + std::to_string(parts) + " of " + std::to_string(partBytes));
            }
        }
    }
}

TEST(LasStreaming, OddRowsInEveryPart) {
    const fs::path dir = fs::path(::testing::TempDir());
    const std::string head =
        "~V\n VERS. 2.0 :\n WRAP. NO :\n~W\n NULL. -999.25 :\n STRT.M 0 :\n"
        " STOP.M 399 :\n~C\n D.M :\n X. :\n Y. :\n~A\n";
    const auto rows = [](std::size_t from, std::size_t to, const char* end) {
        std::string out;
        for (std::size_t i = from; i < to; ++i)
            out += std::to_string(i) + " " + std::to_string(static_cast<double>(i) * 0.25) + " -" +
                   std::to_string(i % 7) + ".5" + end;
        return out;
    };
    const std::vector<std::pair<std::string, std::string>> cases{
        {"plain", rows(0, 400, "\n")},
        {"crlf", rows(0, 400, "\r\n")},
        {"no final line end", rows(0, 400, "\n").substr(0, rows(0, 400, "\n").size() - 1)},
        {"comment and blank", rows(0, 150, "\n") + "# a note\n\n" + rows(150, 400, "\n")},
        {"null words", rows(0, 250, "\n") + "250 -999.25 NaN\n251 n/a 1\n" + rows(252, 400, "\n")},
        {"run-on", rows(0, 300, "\n") + "300 7.330-19508.961\n" + rows(301, 400, "\n")},
        {"short last row", rows(0, 400, "\n") + "400 1\n"},
        {"short row inside", rows(0, 320, "\n") + "320 1\n" + rows(321, 400, "\n")},
        {"bad value", rows(0, 330, "\n") + "330 x 1\n" + rows(331, 400, "\n")},
        {"too many values", rows(0, 200, "\n") + "200 1 2 3\n" + rows(201, 400, "\n")},
        {"section after data", rows(0, 350, "\n") + "~O\n1 2 3\n" + rows(351, 400, "\n")},
        {"lone cr", rows(0, 210, "\n") + rows(210, 260, "\r") + rows(260, 400, "\n")},
        {"trailing blanks", rows(0, 400, "  \n") + "\n\n"},
    };
    for (const auto& [name, data] : cases) {
        const fs::path p = dir / "parts.las";
        {
            std::ofstream out(p, std::ios::binary);
            out << head << data;
        }
        const std::string path = p.string();
        const auto whole = attempt([&] { return parseLas(bytesOf(p), path); });
        for (std::size_t parts : {2, 3, 4, 7}) {
            for (std::size_t chunk : {13, 4096}) {
                for (std::size_t partBytes : {1, 500, 3000}) {
                    expectSame(whole, attempt([&] {
                                   return readLasChunked(path, {}, chunk, 64, partBytes, parts);
                               }),
                               name + ", parts " + std::to_string(parts) + ", chunk " +
                                   std::to_string(chunk) + ", part bytes " +
                                   std::to_string(partBytes));
                }
            }
        }
    }
}

// readLas itself on a log large enough to be read in parts (about 9 MiB): what one thread reads.
TEST(LasStreaming, ALargeLogReadInPartsAsInOne) {
    const fs::path p = fs::path(::testing::TempDir()) / "large.las";
    writeRawLog(p.string(), bench::syntheticRawLog(120000));
    const auto one = attempt([&] {
        return readLasChunked(p.string(), {}, std::size_t{1} << 20, std::size_t{1} << 20,
                              std::size_t{1} << 20, 1);
    });
    ASSERT_TRUE(one.first.has_value()) << one.second;
    EXPECT_EQ(one.first->rowCount(), 120000u);
    expectSame(one, attempt([&] { return readLas(p.string()); }), "readLas");
    expectSame(one, attempt([&] {
                   return readLasChunked(p.string(), {}, std::size_t{1} << 20, std::size_t{1} << 20,
                                         std::size_t{1} << 20, 4);
               }),
               "four parts");
}

TEST(LasStreaming, CrAndCrlfSplitAcrossPieces) {
    const fs::path dir = fs::path(::testing::TempDir());
    const std::string base =
        "~V\r\n VERS. 2.0 :\r\n WRAP. NO :\r\n~W\r NULL. -999.25 :\r~C\r\n"
        " D.M :\r\n X. :\r\n~A\r\n1 2\r\n\r\n3 4\r5 6\n7 8";
    const fs::path p = dir / "crlf.las";
    {
        std::ofstream out(p, std::ios::binary);
        out << base;
    }
    for (std::size_t chunk = 1; chunk < 12; ++chunk) {
        const LasFile f = readLasChunked(p.string(), {}, chunk, chunk);
        ASSERT_EQ(f.rowCount(), 4u) << chunk;
        EXPECT_EQ(f.curves[1].values[3], 8.0);
        EXPECT_EQ(f.rowLines.lineOf(0), 10u);
        EXPECT_EQ(f.rowLines.lineOf(1), 12u);
        EXPECT_EQ(f.rowLines.lineOf(3), 14u);
    }
}

// The progress of a streamed read: after every piece the share of the bytes read, rising to 1 at
// the end; the caller's false stops the read at once (the desktop's Cancel), with ReadCancelled and
// not an InputError, and no later report. The raw-log reader passes its callback through.
TEST(LasStreaming, ProgressRisesToOneAndFalseStopsTheRead) {
    const fs::path p = fs::path(::testing::TempDir()) / "progress.las";
    writeRawLog(p.string(), bench::syntheticRawLog(60000));  // about 5 MiB: several pieces
    std::vector<double> seen;
    RawLogReadOptions options;
    options.progress = [&](double done) {
        seen.push_back(done);
        return true;
    };
    const RawLogFile whole = readRawLog(p.string(), options);
    EXPECT_EQ(whole.log.samples.size(), 60000u);
    ASSERT_GE(seen.size(), 4u);
    EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
    EXPECT_GT(seen.front(), 0.0);
    EXPECT_LT(seen.front(), 0.5);
    EXPECT_DOUBLE_EQ(seen.back(), 1.0);

    std::vector<double> beforeStop;
    options.progress = [&](double done) {
        beforeStop.push_back(done);
        return done < 0.4;
    };
    EXPECT_THROW(readRawLog(p.string(), options), ReadCancelled);
    ASSERT_FALSE(beforeStop.empty());
    EXPECT_GE(beforeStop.back(), 0.4);
    EXPECT_LT(beforeStop.back(), 1.0) << "the read went on to the end";
    EXPECT_EQ(
        std::count_if(beforeStop.begin(), beforeStop.end(), [](double d) { return d >= 0.4; }), 1)
        << "reports after the stop";
}

}  // namespace
}  // namespace apsida::io
