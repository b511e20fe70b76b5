#pragma once
// The Latin-word check of issue 14: a Russian output (the passport's text, the GUI's catalogues)
// may hold a Latin word only from a fixed allow-list — the program's name, the formula and
// estimator names, unit symbols, map-grid codes, the raw log's mnemonics and section letters, file
// kinds and key names — or from the run's own data (the log's header values, its file name, the
// registered name of the map grid), which the caller adds. Numbers, SHA-256 digests, %1-style
// placeholders are not words.

#include <cctype>
#include <regex>
#include <set>
#include <string>

namespace apsida::test {

inline const std::set<std::string>& fixedLatinAllowList() {
    static const std::set<std::string> words = {
        // the program, its error model (apsida-1ax) and the shipped tool model's name
        // (datasheet-1ax: a code, printed as the file gives it)
        "Apsida", "APSIDA", "apsida", "ax", "datasheet", "json", "csv",
        // the formulas and estimators
        "sin", "tg", "ML", "LSQ",
        // unit symbols (°C, g0 and mg, m/s in the raw log's curves)
        "g", "mg", "C",
        // map grids: EPSG and UTM codes (a grid's registered name is the run's: the caller's)
        "EPSG", "UTM",
        // grid coordinates X (north), Y (east); the accelerometers' axes; 3D
        "X", "Y", "Z", "D",
        // the raw log's format, sections and mnemonics (shared/spec/raw-log.md)
        "LAS", "VERSION", "VERS", "WRAP", "YES", "NO", "DLM", "SPACE", "NULL", "STRT", "STOP",
        "TIME", "TEMP", "GYRO", "ACCX", "ACCY", "ACCZ", "FRAM", "DEPT", "LATI", "LONG", "TIE",
        "EKB", "A", "V", "W", "P", "las",
        // the Allan deviation's symbols (ARW N, bias instability B, dwell T, t, depth L, H)
        "ARW", "VRW", "N", "B", "T", "t", "L", "H",
        // file kinds and exchange formats, the checksum's algorithm, the time zone
        "PDF", "pdf", "CSV", "JSON", "WITSML", "PNG", "png", "SHA", "UTC",
        // keys of the keyboard shortcuts, the libraries the About box names
        "Ctrl", "Shift", "Qt", "VTK"};
    return words;
}

/// The Latin words of `text` (UTF-8) that are neither in the fixed list nor in `extra`.
inline std::set<std::string> latinWordsOutside(std::string text,
                                               const std::set<std::string>& extra = {}) {
    // Not words: SHA-256 digests, placeholders (%1, %n, %L1), keyboard shortcuts (Ctrl+E), the
    // names of the files the program writes (predicted-accuracy.csv: a name, as the CLI gives it),
    // the command-line program's name with its command (apsida-cli plan).
    text = std::regex_replace(text, std::regex("[0-9a-f]{64}"), " ");
    text =
        std::regex_replace(text, std::regex("[A-Za-z0-9_-]+\\.(csv|pdf|las|json|xml|png)\\b"), " ");
    text = std::regex_replace(text, std::regex("apsida-cli( [a-z]+)?"), " ");
    text = std::regex_replace(text, std::regex("%L?[0-9n]"), " ");
    text = std::regex_replace(text, std::regex("(Ctrl|Shift|Alt)\\+[A-Za-z0-9]+"), " ");
    std::set<std::string> out;
    std::string word;
    const auto flush = [&] {
        if (!word.empty() && !fixedLatinAllowList().count(word) && !extra.count(word))
            out.insert(word);
        word.clear();
    };
    for (const char c : text) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x80 && std::isalpha(u))
            word += c;
        else
            flush();
    }
    flush();
    return out;
}

/// The Latin words of several values (the log's header values, its file name) as an allow-list.
inline std::set<std::string> latinWordsOf(const std::string& text) {
    std::set<std::string> out;
    std::string word;
    for (const char c : text + " ") {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x80 && std::isalpha(u)) {
            word += c;
        } else {
            if (!word.empty())
                out.insert(word);
            word.clear();
        }
    }
    return out;
}

}  // namespace apsida::test
