#include "LasFile.h"

#include <algorithm>

#include "NumberParsing.h"
#include "Text.h"

namespace apsida::io {

bool LasSection::equalsIgnoreCase(std::string_view a, std::string_view b) {
    return equalsIgnoreCaseAscii(a, b);
}

const LasHeaderItem* LasSection::find(std::string_view mnemonic) const {
    for (const LasHeaderItem& item : items) {
        if (equalsIgnoreCase(item.mnemonic, mnemonic))
            return &item;
    }
    return nullptr;
}

std::size_t LasRowLines::lineOf(std::size_t row) const {
    if (runs_.empty())
        return 0;
    auto it = std::upper_bound(runs_.begin(), runs_.end(), row,
                               [](std::size_t r, const Run& run) { return r < run.row; });
    if (it != runs_.begin())
        --it;
    return it->line + (row - it->row);
}

const LasCurve* LasFile::curve(std::string_view mnemonic) const {
    for (const LasCurve& c : curves) {
        if (LasSection::equalsIgnoreCase(c.info.mnemonic, mnemonic))
            return &c;
    }
    return nullptr;
}

std::optional<double> LasFile::numberOf(const LasHeaderItem* item) const {
    if (item == nullptr)
        return std::nullopt;
    if (auto v = parseDouble(item->value))
        return v;
    if (decimalMark == ',' && std::count(item->value.begin(), item->value.end(), ',') == 1 &&
        item->value.find('.') == std::string::npos) {
        std::string text = item->value;
        std::replace(text.begin(), text.end(), ',', '.');
        return parseDouble(text);
    }
    return std::nullopt;
}

}  // namespace apsida::io
