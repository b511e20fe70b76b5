#include "LasWriter.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "AtomicFileWriter.h"

namespace apsida::io {

namespace {

constexpr std::size_t kFlushSize = std::size_t{1} << 20;

/// value as text: fixed with decimals, or the shortest round-trip form.
std::string_view formatNumber(double value, const std::optional<int>& decimals, char* buf,
                              std::size_t size) {
    const auto r = decimals
                       ? std::to_chars(buf, buf + size, value, std::chars_format::fixed, *decimals)
                       : std::to_chars(buf, buf + size, value);
    std::string_view text(buf, static_cast<std::size_t>(r.ptr - buf));
    if (text == "-0" || (text.starts_with("-0.") && text.find_first_not_of("0.", 1) == text.npos))
        text.remove_prefix(1);  // "-0.000" is 0.000
    return text;
}

/// Header lines have no line breaks, and a ':' in a description would move the split.
std::string oneLine(std::string_view text, bool noColon = false) {
    std::string out(text);
    for (char& c : out) {
        if (c == '\n' || c == '\r' || (noColon && c == ':'))
            c = ' ';
    }
    return out;
}

class Writer {
  public:
    Writer(const LasDocument& doc, std::function<void(std::string_view)> sink)
        : doc_(doc), sink_(std::move(sink)) {}

    void write() {
        check();
        out_ += "~VERSION INFORMATION\n";
        section({{"VERS", "VERS", "", "2.0", "CWLS LOG ASCII STANDARD - VERSION 2.0", 0},
                 {"WRAP", "WRAP", "", "NO", "ONE LINE PER INDEX STEP", 0}});
        out_ += "~WELL INFORMATION\n";
        std::vector<LasHeaderItem> well = indexItems();
        well.insert(well.end(), doc_.well.begin(), doc_.well.end());
        section(well);
        if (!doc_.parameters.empty()) {
            out_ += "~PARAMETER INFORMATION\n";
            section(doc_.parameters);
        }
        out_ += "~CURVE INFORMATION\n";
        std::vector<LasHeaderItem> curves;
        for (const LasWriteCurve& c : doc_.curves)
            curves.push_back({c.mnemonic, c.mnemonic, c.unit, "", c.description, 0});
        section(curves);
        if (!doc_.otherText.empty()) {
            out_ += "~OTHER\n";
            out_ += doc_.otherText;
            if (!doc_.otherText.ends_with('\n'))
                out_ += '\n';
        }
        data();
        sink_(out_);
    }

  private:
    void check() const {
        if (doc_.curves.empty())
            throw std::invalid_argument("LAS writer: no curves");
        for (const LasWriteCurve& c : doc_.curves) {
            if (c.values == nullptr || c.values->size() != doc_.curves[0].values->size())
                throw std::invalid_argument("LAS writer: curve " + c.mnemonic +
                                            " differs in length from the index");
        }
    }

    std::string number(double v, const std::optional<int>& decimals) const {
        char buf[64];
        return std::string(formatNumber(v, decimals, buf, sizeof buf));
    }

    std::vector<LasHeaderItem> indexItems() const {
        const LasWriteCurve& index = doc_.curves.front();
        const std::vector<double>& raw = *index.values;
        const auto v = [&](std::size_t i) { return raw[i] * index.scale; };
        std::string strt;
        std::string stop;
        std::string step = "0";
        if (!raw.empty()) {
            const std::size_t n = raw.size();
            strt = number(v(0), index.decimals);
            stop = number(v(n - 1), index.decimals);
            if (n > 1) {
                // A constant step (to the printed precision) is stated; otherwise STEP 0.
                const double s = (v(n - 1) - v(0)) / static_cast<double>(n - 1);
                const double tolerance =
                    index.decimals ? 0.5 * std::pow(10.0, -*index.decimals) : 1e-9 * std::fabs(s);
                bool constant = true;
                for (std::size_t i = 1; i < n && constant; ++i)
                    constant = std::fabs((v(i) - v(i - 1)) - s) <= tolerance + 1e-12;
                if (constant)
                    step = number(s, index.decimals);
            }
        }
        return {{"STRT", "STRT", index.unit, strt, "START", 0},
                {"STOP", "STOP", index.unit, stop, "STOP", 0},
                {"STEP", "STEP", index.unit, step, "STEP", 0},
                {"NULL", "NULL", "", doc_.nullText, "NULL VALUE", 0}};
    }

    /// " MNEM.UNIT   VALUE : DESCRIPTION", the columns aligned within the section.
    void section(const std::vector<LasHeaderItem>& items) {
        std::size_t headWidth = 0;
        std::size_t valueWidth = 0;
        for (const LasHeaderItem& item : items) {
            headWidth = std::max(headWidth, item.mnemonic.size() + 1 + item.unit.size());
            valueWidth = std::max(valueWidth, oneLine(item.value).size());
        }
        for (const LasHeaderItem& item : items) {
            std::string head = oneLine(item.mnemonic) + "." + oneLine(item.unit);
            const std::string value = oneLine(item.value);
            out_ += ' ';
            out_ += head;
            out_.append(headWidth - head.size() + 2, ' ');
            out_ += value;
            out_.append(valueWidth - value.size() + 1, ' ');
            out_ += ": ";
            out_ += oneLine(item.description, true);
            out_ += '\n';
        }
    }

    void data() {
        const std::size_t n = doc_.curves.size();
        std::vector<std::size_t> width(n);
        char buf[64];
        for (std::size_t k = 0; k < n; ++k) {
            const LasWriteCurve& c = doc_.curves[k];
            std::size_t w = c.mnemonic.size();
            bool anyNull = false;
            double lo = std::numeric_limits<double>::infinity();
            double hi = -std::numeric_limits<double>::infinity();
            for (double raw : *c.values) {
                const double v = raw * c.scale;
                if (std::isnan(v)) {
                    anyNull = true;
                } else if (c.decimals) {
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                } else {  // the shortest form has no simple widest value
                    w = std::max(w, formatNumber(v, c.decimals, buf, sizeof buf).size());
                }
            }
            if (c.decimals && lo <= hi) {
                for (double v : {lo, hi})
                    w = std::max(w, formatNumber(v, c.decimals, buf, sizeof buf).size());
            }
            if (anyNull)
                w = std::max(w, doc_.nullText.size());
            if (k == 0)
                w = std::max(w, c.mnemonic.size() + 3);  // room for "~A " above the column
            width[k] = w;
        }
        out_ += "~A";
        for (std::size_t k = 0; k < n; ++k) {
            const std::string& m = doc_.curves[k].mnemonic;
            const std::size_t field = k == 0 ? width[0] : width[k] + 1;
            const std::size_t used = (k == 0 ? 2 : 0) + m.size();
            out_.append(field > used ? field - used : 1, ' ');
            out_ += m;
        }
        out_ += '\n';
        const std::size_t rows = doc_.curves[0].values->size();
        for (std::size_t i = 0; i < rows; ++i) {
            for (std::size_t k = 0; k < n; ++k) {
                const LasWriteCurve& c = doc_.curves[k];
                const double v = (*c.values)[i] * c.scale;
                const std::string_view text = std::isnan(v)
                                                  ? std::string_view(doc_.nullText)
                                                  : formatNumber(v, c.decimals, buf, sizeof buf);
                const std::size_t pad =
                    (k == 0 ? 0 : 1) + width[k] - std::min(width[k], text.size());
                out_.append(pad, ' ');
                out_ += text;
            }
            out_ += '\n';
            if (out_.size() >= kFlushSize) {
                sink_(out_);
                out_.clear();
            }
        }
    }

    const LasDocument& doc_;
    std::function<void(std::string_view)> sink_;
    std::string out_;
};

}  // namespace

void writeLas(const std::string& path, const LasDocument& doc) {
    AtomicFileWriter file(path);
    Writer(doc, [&](std::string_view bytes) { file.write(bytes); }).write();
    file.commit();
}

std::string formatLas(const LasDocument& doc) {
    std::string text;
    Writer(doc, [&](std::string_view bytes) { text += bytes; }).write();
    return text;
}

}  // namespace apsida::io
