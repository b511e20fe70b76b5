#pragma once
// A small CSV table reader: '#' comment lines and blank lines skipped, the first other line is the
// header, fields split at the delimiter with double quotes honoured; UTF-8 BOM and CRLF accepted.
// Every cell keeps its line number so that errors can say "FILE:LINE: what".

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace apsida::io {

class CsvTable {
  public:
    struct Row {
        std::size_t line = 0;  ///< 1-based line in the file
        std::vector<std::string> cells;
    };

    /// Reads the file; throws InputError when it cannot be opened, is empty or has no header.
    static CsvTable read(const std::string& path, char delimiter = ',');
    /// Parses text as if read from a file named path.
    static CsvTable parse(const std::string& text, const std::string& path, char delimiter = ',');

    [[nodiscard]] const std::string& path() const { return path_; }
    [[nodiscard]] const std::vector<std::string>& header() const { return header_; }
    [[nodiscard]] std::size_t headerLine() const { return headerLine_; }
    [[nodiscard]] const std::vector<Row>& rows() const { return rows_; }

    /// Index of a column by its name (exact, after trimming), if present.
    [[nodiscard]] std::optional<std::size_t> findColumn(const std::string& name) const;
    /// Index of a column that must be present; throws InputError at the header's line.
    [[nodiscard]] std::size_t requireColumn(const std::string& name) const;

    /// The cell as a number; throws InputError (file, line, column, text) when it is missing,
    /// empty or not a number.
    [[nodiscard]] double number(const Row& row, std::size_t column) const;
    /// The cell as a number, or nothing when it is empty; throws when it is text.
    [[nodiscard]] std::optional<double> optionalNumber(const Row& row, std::size_t column) const;

  private:
    std::string path_;
    std::vector<std::string> header_;
    std::size_t headerLine_ = 0;
    std::vector<Row> rows_;
};

}  // namespace apsida::io
