#pragma once
// The reader of result.json (io/ResultJson.h, its writer): what `apsida-cli summary` gathers of a
// run — the well, the run's start, the stations solved and rejected, the spans, the QC flags (the
// run's, the stations' and the spans'), the warnings, the deepest point's MD and the accuracy at
// TD. Read through io/FileBytes.h as every reader, so a directory, a missing or an unreadable file
// give the same "FILE: what"; a file that is not a result.json is an InputError too.

#include <cstddef>
#include <optional>
#include <string>

namespace apsida::io {

struct RunSummary {
    std::string well;      ///< source.well; empty when the log names none
    std::string runStart;  ///< source.timeStart, else source.date; empty when neither
    std::size_t stationsOk = 0, stationsRejected = 0;
    std::size_t spans = 0;    ///< continuous spans found, solved or not
    std::size_t qcFlags = 0;  ///< the run's, every station's and every solved span's flags
    std::size_t warnings = 0;
    /// MD of the deepest point [m]: uncertainty.atTd's, else the trajectory's last; none when the
    /// run has no trajectory.
    std::optional<double> tdMeasuredDepth;
    /// The 95 % horizontal ellipse's semi-axes and the TVD's 95 % half-width at TD [m]; none when
    /// the run states no accuracy (uncertainty.atTd null).
    std::optional<double> ellipse95Major, ellipse95Minor, tvd95;
};

/// The summary of one result.json. Throws InputError "FILE: what" when the file cannot be read,
/// is no JSON ("not a result.json: …") or no document of `apsida-cli process` (its "format" is
/// another, or it holds no "stations" array).
RunSummary readRunSummary(const std::string& path);
/// The same from the text of one (path: for the messages).
RunSummary parseRunSummary(const std::string& text, const std::string& path);

}  // namespace apsida::io
