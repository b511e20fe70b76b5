#include "CsvTable.h"

#include "FileBytes.h"
#include "InputError.h"
#include "NumberParsing.h"
#include "Text.h"

namespace apsida::io {

namespace {

std::vector<std::string> splitFields(std::string_view line, char delimiter, const std::string& path,
                                     std::size_t lineNo) {
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char ch = line[i];
        if (quoted) {
            if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (ch == '"') {
                quoted = false;
            } else {
                field += ch;
            }
        } else if (ch == '"') {
            quoted = true;
        } else if (ch == delimiter) {
            fields.emplace_back(trim(field));
            field.clear();
        } else {
            field += ch;
        }
    }
    if (quoted)
        throw InputError(path, lineNo, "unterminated quoted field");
    fields.emplace_back(trim(field));
    return fields;
}

}  // namespace

CsvTable CsvTable::read(const std::string& path, char delimiter) {
    return parse(readFileBytes(path), path, delimiter);
}

CsvTable CsvTable::parse(const std::string& text, const std::string& path, char delimiter) {
    CsvTable table;
    table.path_ = path;
    std::string_view rest(text);
    if (rest.starts_with("\xEF\xBB\xBF"))
        rest.remove_prefix(3);
    if (trim(rest).empty())
        throw InputError(path, "the file is empty");
    for (const TextLine& textLine : splitLines(rest)) {
        const std::string_view line = textLine.text;
        const std::size_t lineNo = textLine.number;
        const std::string_view content = trim(line);
        if (content.empty() || content.front() == '#')
            continue;
        auto fields = splitFields(line, delimiter, path, lineNo);
        if (table.header_.empty()) {
            table.header_ = std::move(fields);
            table.headerLine_ = lineNo;
        } else {
            table.rows_.push_back(Row{lineNo, std::move(fields)});
        }
    }
    if (table.header_.empty())
        throw InputError(path, "no header line");
    return table;
}

std::optional<std::size_t> CsvTable::findColumn(const std::string& name) const {
    for (std::size_t i = 0; i < header_.size(); ++i) {
        if (header_[i] == name)
            return i;
    }
    return std::nullopt;
}

std::size_t CsvTable::requireColumn(const std::string& name) const {
    if (auto i = findColumn(name))
        return *i;
    throw InputError(path_, headerLine_, "missing column '" + name + "'");
}

std::optional<double> CsvTable::optionalNumber(const Row& row, std::size_t column) const {
    if (column >= row.cells.size()) {
        throw InputError(path_, row.line,
                         "expected " + std::to_string(header_.size()) + " values, found " +
                             std::to_string(row.cells.size()));
    }
    const std::string& cell = row.cells[column];
    if (cell.empty())
        return std::nullopt;
    if (auto v = parseDouble(cell))
        return v;
    const std::string name = column < header_.size() ? header_[column] : "?";
    throw InputError(path_, row.line, "column '" + name + "': '" + cell + "' is not a number");
}

double CsvTable::number(const Row& row, std::size_t column) const {
    if (auto v = optionalNumber(row, column))
        return *v;
    const std::string name = column < header_.size() ? header_[column] : "?";
    throw InputError(path_, row.line, "column '" + name + "' is empty");
}

}  // namespace apsida::io
