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

void expectSameRead(const fs::path& p, std::size_t chunk) {
    const std::string path = p.string();
    const std::string bytes = bytesOf(p);
    // parseLas detects a decimal comma from all the data, a stream from its first MiB: with a
    // comma in the file the pieces are made small but the detection window kept.
    const std::size_t detect = bytes.find(',') == std::string::npos ? chunk : std::size_t{1} << 20;
    const auto whole = attempt([&] { return parseLas(bytes, path); });
    const auto streamed = attempt([&] { return readLasChunked(path, {}, chunk, detect); });
    ASSERT_EQ(whole.first.has_value(), streamed.first.has_value())
        << path << " chunk " << chunk << ": " << whole.second << streamed.second;
    if (!whole.first) {
        EXPECT_EQ(whole.second, streamed.second) << chunk;
        return;
    }
    const LasFile& a = *whole.first;
    const LasFile& b = *streamed.first;
    ASSERT_EQ(a.curves.size(), b.curves.size()) << path;
    EXPECT_EQ(a.decimalMark, b.decimalMark) << path;
    for (std::size_t k = 0; k < a.curves.size(); ++k) {
        const auto& x = a.curves[k].values;
        const auto& y = b.curves[k].values;
        ASSERT_EQ(x.size(), y.size()) << path << " " << a.curves[k].info.mnemonic;
        for (std::size_t i = 0; i < x.size(); ++i) {
            EXPECT_TRUE(x[i] == y[i] || (std::isnan(x[i]) && std::isnan(y[i])))
                << path << " row " << i;
        }
    }
    for (std::size_t i = 0; i < a.rowCount(); ++i)
        EXPECT_EQ(a.rowLines.lineOf(i), b.rowLines.lineOf(i)) << path << " row " << i;
    EXPECT_EQ(a.warnings.size(), b.warnings.size()) << path;
    EXPECT_EQ(a.otherSection.text, b.otherSection.text) << path;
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
