#include "RawLogReader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "InputError.h"
#include "NumberParsing.h"
#include "Text.h"
#include "core/base/Units.h"

namespace apsida::io {

namespace {

namespace u = core::units;

/// A unit the profile knows: its spellings (upper case, blanks removed, '°' read as DEG) and the
/// factor (and offset) to the SI unit of core::RawLog.
struct UnitRule {
    std::vector<std::string_view> spellings;
    double factor = 1.0;
    double offset = 0.0;
};

struct Quantity {
    std::string_view expected;  ///< the profile's unit, for messages
    std::vector<UnitRule> rules;
};

const Quantity kTime{
    "S",
    {{{"S", "SEC", "SECS", "SECOND", "SECONDS"}, 1.0}, {{"MS", "MSEC"}, 1e-3}, {{"MIN"}, 60.0}}};
const Quantity kLength{
    "M",
    {{{"M", "METER", "METERS", "METRE", "METRES"}, 1.0}, {{"FT", "F", "FEET", "FOOT"}, 0.3048}}};
const Quantity kRate{"DEG/H",
                     {{{"DEG/H", "DEG/HR", "DEG/HOUR", "DEGH", "DPH"}, u::kDegreePerHour},
                      {{"DEG/S", "DEG/SEC"}, u::kDegree},
                      {{"RAD/S", "RAD/SEC"}, 1.0}}};
const Quantity kSpecificForce{
    "G",
    {{{"G", "GN", "G0"}, 1.0}, {{"M/S2", "M/S^2", "M/S**2", "M/SEC2"}, 1.0 / u::kStandardGravity}}};
const Quantity kAngle{"DEG", {{{"DEG", "DEGS", "DEGREE", "DEGREES"}, u::kDegree}, {{"RAD"}, 1.0}}};
const Quantity kTemperature{"DEGC", {{{"DEGC", "C", "CELSIUS"}, 1.0}, {{"K"}, 1.0, -273.15}}};
const Quantity kGSensitivity{
    "DEG/H/G",
    {{{"DEG/H/G", "DEG/HR/G", "DEG/HOUR/G", "(DEG/H)/G"}, u::kDegreePerHour}, {{"RAD/S/G"}, 1.0}}};
const Quantity kPpm{"PPM", {{{"PPM"}, u::kPpm}}};

/// "deg/h", "°/h", "Deg / Hr" -> "DEG/H", "DEG/H", "DEG/HR".
std::string normalizedUnit(std::string_view unit) {
    std::string out;
    for (std::size_t i = 0; i < unit.size(); ++i) {
        const char c = unit[i];
        if (c == ' ' || c == '\t')
            continue;
        // U+00B0 degree sign, U+00BA masculine ordinal (a common look-alike)
        if (static_cast<unsigned char>(c) == 0xC2 && i + 1 < unit.size() &&
            (static_cast<unsigned char>(unit[i + 1]) == 0xB0 ||
             static_cast<unsigned char>(unit[i + 1]) == 0xBA)) {
            out += "DEG";
            ++i;
            continue;
        }
        out += c;
    }
    return toUpperAscii(out);
}

const UnitRule* findUnit(const Quantity& q, std::string_view unit) {
    const std::string n = normalizedUnit(unit);
    for (const UnitRule& rule : q.rules) {
        if (std::find(rule.spellings.begin(), rule.spellings.end(), n) != rule.spellings.end())
            return &rule;
    }
    return nullptr;
}

std::string knownSpellings(const Quantity& q) {
    std::string out;
    for (const UnitRule& rule : q.rules) {
        for (std::string_view s : rule.spellings) {
            if (!out.empty())
                out += ", ";
            out += s;
        }
    }
    return out;
}

struct RequiredCurve {
    std::string_view mnemonic;
    const Quantity* quantity;
};

const std::array<RequiredCurve, 7> kRequired{{{"TIME", &kTime},
                                              {"DEPT", &kLength},
                                              {"GYRO", &kRate},
                                              {"ACCX", &kSpecificForce},
                                              {"ACCY", &kSpecificForce},
                                              {"ACCZ", &kSpecificForce},
                                              {"FRAM", &kAngle}}};

class Profile {
  public:
    Profile(LasFile&& las, const RawLogReadOptions& options)
        : las_(std::move(las)), options_(options) {}

    RawLogFile apply() {
        out_.path = las_.path;
        out_.encoding = las_.encoding;
        out_.decimalMark = las_.decimalMark;
        out_.warnings = las_.warnings;
        readWell();
        readParameters();
        out_.header.otherText = las_.otherSection.text;
        readCurves();
        checkTime();
        findGaps();
        out_.rowLines = std::move(las_.rowLines);
        return std::move(out_);
    }

  private:
    [[noreturn]] void fail(std::size_t line, const std::string& what) const {
        throw InputError(las_.path, line, what);
    }
    void warn(std::size_t line, WarningKind kind, std::vector<std::string> values = {},
              std::optional<double> time = std::nullopt) {
        out_.warnings.push_back(Warning::make(las_.path, line, kind, std::move(values), time));
    }

    /// The number of item, in the SI unit of q; nothing when absent or its value is empty.
    std::optional<double> number(const LasHeaderItem* item, const Quantity& q,
                                 std::string_view section) const {
        if (item == nullptr || trim(item->value).empty())
            return std::nullopt;
        std::optional<double> v = parseDouble(item->value);
        if (!v && las_.decimalMark == ',') {
            std::string t = item->value;
            std::replace(t.begin(), t.end(), ',', '.');
            v = parseDouble(t);
        }
        if (!v || !std::isfinite(*v)) {
            fail(item->line, std::string(section) + " " + item->mnemonic + ": '" + item->value +
                                 "' is not a number");
        }
        // An empty unit on a header item means the profile's own.
        const UnitRule* rule =
            trim(item->unit).empty() ? &q.rules.front() : findUnit(q, item->unit);
        if (rule == nullptr) {
            fail(item->line, std::string(section) + " " + item->mnemonic + ": unit '" + item->unit +
                                 "' is not known (expected " + std::string(q.expected) + ")");
        }
        return *v * rule->factor + rule->offset;
    }

    std::string wellString(std::string_view mnemonic) const {
        const LasHeaderItem* item = las_.wellSection.find(mnemonic);
        return item == nullptr ? std::string() : item->value;
    }

    void readWell() {
        RawLogStrings& s = out_.header.strings;
        s.company = wellString("COMP");
        s.well = wellString("WELL");
        s.field = wellString("FLD");
        s.location = wellString("LOC");
        s.serviceCompany = wellString("SRVC");
        s.date = wellString("DATE");
        s.uwi = wellString("UWI");

        core::WellSite& site = out_.log.site;
        const LasHeaderItem* lati = las_.wellSection.find("LATI");
        if (lati != nullptr && !trim(lati->value).empty()) {
            site.latitude = checkedAngle(lati, 90.0);
        } else if (options_.requireLatitude) {
            fail(0, lati == nullptr ? "no latitude: ~W LATI is missing; give --latitude"
                                    : "no latitude: ~W LATI has no value; give --latitude");
        } else {
            site.latitude = std::numeric_limits<double>::quiet_NaN();
        }
        const LasHeaderItem* lon = las_.wellSection.find("LONG");
        if (lon == nullptr || trim(lon->value).empty())
            fail(0, "no longitude: ~W LONG is missing");
        site.longitude = checkedAngle(lon, 180.0);
        site.groundElevation = number(las_.wellSection.find("ELEV"), kLength, "~W");
        site.rotaryTableElevation = number(las_.wellSection.find("EKB"), kLength, "~W");
    }

    double checkedAngle(const LasHeaderItem* item, double limitDeg) const {
        const double rad = *number(item, kAngle, "~W");
        if (std::fabs(rad) > limitDeg * u::kDegree * (1.0 + 1e-12)) {
            fail(item->line, "~W " + item->mnemonic + " " + item->value + " is out of range [-" +
                                 std::to_string(static_cast<int>(limitDeg)) + ", " +
                                 std::to_string(static_cast<int>(limitDeg)) + "] degrees");
        }
        return rad;
    }

    void readParameters() {
        const LasSection& p = las_.parameterSection;
        out_.parameters = p.items;
        const auto num = [&](std::string_view m, const Quantity& q) {
            return number(p.find(m), q, "~P");
        };
        core::ProbeParameters& probe = out_.log.probe;
        probe.gyro.gSensitivity.x() = num("GKX", kGSensitivity).value_or(0.0);
        probe.gyro.gSensitivity.y() = num("GKY", kGSensitivity).value_or(0.0);
        probe.gyro.gSensitivity.z() = num("GKZ", kGSensitivity).value_or(0.0);
        probe.gyro.scaleFactor = num("GSF", kPpm).value_or(0.0);
        probe.whipstockOffset = num("FOFS", kAngle).value_or(0.0);

        static constexpr std::array<std::string_view, 4> kTie{"TIEMD", "TIETVD", "TIEN", "TIEE"};
        std::array<std::optional<double>, 4> tie;
        std::string present;
        std::string missing;
        std::size_t firstLine = 0;
        for (std::size_t i = 0; i < kTie.size(); ++i) {
            tie[i] = num(kTie[i], kLength);
            std::string& list = tie[i] ? present : missing;
            if (!list.empty())
                list += ' ';
            list += kTie[i];
            if (tie[i] && firstLine == 0)
                firstLine = p.find(kTie[i])->line;
        }
        const auto inc = num("TIEINC", kAngle);
        const auto az = num("TIEAZ", kAngle);
        if (!present.empty() && !missing.empty()) {
            fail(firstLine, "partial tie-on: " + present + " given but " + missing +
                                " missing (TIEMD TIETVD TIEN TIEE: all four or none)");
        }
        if (present.empty() && (inc || az)) {
            const LasHeaderItem* item = p.find(inc ? "TIEINC" : "TIEAZ");
            fail(item->line,
                 "partial tie-on: " + item->mnemonic + " given without TIEMD TIETVD TIEN TIEE");
        }
        if (!present.empty()) {
            core::TieOn t;
            t.measuredDepth = *tie[0];
            t.verticalDepth = *tie[1];
            t.north = *tie[2];
            t.east = *tie[3];
            t.inclination = inc;
            t.azimuth = az;
            probe.tieOn = t;
        }

        static constexpr std::array<std::string_view, 13> kKnown{
            "TOOL",  "SNUM",   "GKX",  "GKY",  "GKZ",    "GSF",  "FOFS",
            "TIEMD", "TIETVD", "TIEN", "TIEE", "TIEINC", "TIEAZ"};
        for (const LasHeaderItem& item : p.items) {
            const bool known = std::any_of(kKnown.begin(), kKnown.end(), [&](std::string_view k) {
                return equalsIgnoreCaseAscii(item.mnemonic, k);
            });
            if (equalsIgnoreCaseAscii(item.mnemonic, "TOOL"))
                out_.header.strings.tool = item.value;
            else if (equalsIgnoreCaseAscii(item.mnemonic, "SNUM"))
                out_.header.strings.serialNumber = item.value;
            if (!known)
                out_.header.otherParameters.push_back(item);
        }
    }

    /// The index of the curve mnemonic in las_.curves, or fails naming it.
    std::size_t requiredCurve(std::string_view mnemonic) const {
        for (std::size_t i = 0; i < las_.curves.size(); ++i) {
            if (equalsIgnoreCaseAscii(las_.curves[i].info.mnemonic, mnemonic))
                return i;
        }
        fail(las_.curveSection.line,
             "required curve " + std::string(mnemonic) + " is missing from ~C");
    }

    const UnitRule& curveUnit(const LasCurve& c, std::string_view mnemonic,
                              const Quantity& q) const {
        if (trim(c.info.unit).empty()) {
            fail(c.info.line, "curve " + std::string(mnemonic) + " has no unit (expected " +
                                  std::string(q.expected) + ")");
        }
        const UnitRule* rule = findUnit(q, c.info.unit);
        if (rule == nullptr) {
            fail(c.info.line, "curve " + std::string(mnemonic) + ": unit '" + c.info.unit +
                                  "' is not known (expected " + std::string(q.expected) +
                                  "; known: " + knownSpellings(q) + ")");
        }
        return *rule;
    }

    /// Moves the values of curve i out of las_, converted in place to SI.
    std::vector<double> take(std::size_t i, const UnitRule& rule) {
        std::vector<double> v = std::move(las_.curves[i].values);
        if (rule.factor != 1.0 || rule.offset != 0.0) {
            for (double& x : v)
                x = x * rule.factor + rule.offset;
        }
        return v;
    }

    void readCurves() {
        std::array<std::size_t, kRequired.size()> index{};
        std::array<const UnitRule*, kRequired.size()> rule{};
        for (std::size_t k = 0; k < kRequired.size(); ++k) {
            index[k] = requiredCurve(kRequired[k].mnemonic);
            rule[k] =
                &curveUnit(las_.curves[index[k]], kRequired[k].mnemonic, *kRequired[k].quantity);
        }
        if (index[0] != 0)
            warn(las_.curves[index[0]].info.line, WarningKind::TimeNotFirst);
        std::optional<std::size_t> temp;
        for (std::size_t i = 0; i < las_.curves.size(); ++i) {
            if (equalsIgnoreCaseAscii(las_.curves[i].info.mnemonic, "TEMP"))
                temp = i;
        }
        const UnitRule* tempRule =
            temp ? &curveUnit(las_.curves[*temp], "TEMP", kTemperature) : nullptr;
        if (las_.rowCount() == 0)
            fail(las_.dataSection.line, "the ~A section holds no data rows");
        for (std::size_t k = 1; k < kRequired.size(); ++k) {
            const std::vector<double>& v = las_.curves[index[k]].values;
            if (std::all_of(v.begin(), v.end(), [](double x) { return std::isnan(x); })) {
                fail(las_.curves[index[k]].info.line,
                     "curve " + std::string(kRequired[k].mnemonic) +
                         " has no usable sample (every value is NULL)");
            }
        }

        core::RawSamples& s = out_.log.samples;
        s.time = take(index[0], *rule[0]);
        s.depth = take(index[1], *rule[1]);
        s.gyroRate = take(index[2], *rule[2]);
        s.accelX = take(index[3], *rule[3]);
        s.accelY = take(index[4], *rule[4]);
        s.accelZ = take(index[5], *rule[5]);
        s.frameAngle = take(index[6], *rule[6]);
        for (double& f : s.frameAngle)
            f = u::wrapTwoPi(f);
        if (temp) {
            s.temperature = take(*temp, *tempRule);
            if (std::all_of(s.temperature.begin(), s.temperature.end(),
                            [](double x) { return std::isnan(x); }))
                warn(las_.curves[*temp].info.line, WarningKind::TemperatureUnusable);
        }
        for (std::size_t i = 0; i < las_.curves.size(); ++i) {
            const bool used = std::find(index.begin(), index.end(), i) != index.end() || temp == i;
            if (used)
                continue;
            LasCurve& c = las_.curves[i];
            out_.header.extraCurves.push_back({c.info.mnemonic, c.info.unit, c.info.description,
                                               std::move(c.values), c.info.line});
        }
    }

    /// TIME present on every row and increasing: a row repeating the previous row's time is
    /// dropped with a warning (a logger that wrote one stamp twice), time going back is refused.
    void checkTime() {
        const std::vector<double>& t = out_.log.samples.time;
        constexpr std::size_t kReported = 100;
        std::vector<std::size_t> repeats;
        std::size_t kept = 0;  // the last row kept
        for (std::size_t i = 0; i < t.size(); ++i) {
            if (std::isnan(t[i]))
                fail(las_.rowLines.lineOf(i), "TIME is missing (NULL): every row needs a time");
            if (i == 0)
                continue;
            if (t[i] == t[kept]) {
                repeats.push_back(i);
                if (repeats.size() <= kReported)
                    warn(las_.rowLines.lineOf(i), WarningKind::TimeRepeated,
                         {warningNumber(t[i], 12), std::to_string(las_.rowLines.lineOf(kept))},
                         t[i]);
                continue;
            }
            if (!(t[i] > t[kept])) {
                std::ostringstream msg;
                msg.precision(12);
                msg << "TIME " << t[i] << " s does not increase (" << t[kept] << " s on line "
                    << las_.rowLines.lineOf(kept) << ")";
                fail(las_.rowLines.lineOf(i), msg.str());
            }
            kept = i;
        }
        if (repeats.size() > kReported)
            warn(0, WarningKind::TimeRepeatedTotal,
                 {std::to_string(repeats.size()), std::to_string(kReported)});
        if (!repeats.empty())
            dropRows(repeats);
    }

    /// Removes the rows (ascending) from every sample vector and from the row lines.
    void dropRows(const std::vector<std::size_t>& rows) {
        core::RawSamples& s = out_.log.samples;
        std::vector<std::vector<double>*> vectors{&s.time,   &s.depth,  &s.gyroRate,  &s.accelX,
                                                  &s.accelY, &s.accelZ, &s.frameAngle};
        if (!s.temperature.empty())
            vectors.push_back(&s.temperature);
        for (RawLogExtraCurve& c : out_.header.extraCurves)
            vectors.push_back(&c.values);
        const std::size_t n = s.time.size();
        const auto keep = [&](auto&& each) {
            std::size_t next = 0, out = 0;
            for (std::size_t i = 0; i < n; ++i) {
                if (next < rows.size() && rows[next] == i)
                    ++next;
                else
                    each(out++, i);
            }
            return out;
        };
        for (std::vector<double>* v : vectors)
            v->resize(keep([&](std::size_t to, std::size_t from) { (*v)[to] = (*v)[from]; }));
        LasRowLines lines;
        keep([&](std::size_t to, std::size_t from) { lines.add(to, las_.rowLines.lineOf(from)); });
        las_.rowLines = std::move(lines);
    }

    void findGaps() {
        const std::vector<double>& t = out_.log.samples.time;
        if (t.size() < 3 || !(options_.gapFactor > 0.0))
            return;
        // The median step from at most ~64 k steps spread over the log: cheap on long logs.
        const std::size_t steps = t.size() - 1;
        const std::size_t stride = std::max<std::size_t>(1, steps / 65536);
        std::vector<double> sample;
        sample.reserve(steps / stride + 1);
        for (std::size_t i = 1; i < t.size(); i += stride)
            sample.push_back(t[i] - t[i - 1]);
        auto mid = sample.begin() + static_cast<std::ptrdiff_t>(sample.size() / 2);
        std::nth_element(sample.begin(), mid, sample.end());
        const double median = *mid;
        const double limit = options_.gapFactor * median;
        constexpr std::size_t kMaxWarnings = 100;
        for (std::size_t i = 1; i < t.size(); ++i) {
            const double step = t[i] - t[i - 1];
            if (step <= limit)
                continue;
            const std::size_t line = las_.rowLines.lineOf(i);
            out_.timeGaps.push_back({i, line, step});
            if (out_.timeGaps.size() <= kMaxWarnings)
                warn(line, WarningKind::TimeGap, {warningNumber(step), warningNumber(median)},
                     t[i]);
        }
        if (out_.timeGaps.size() > kMaxWarnings)
            warn(0, WarningKind::TimeGapsTotal,
                 {std::to_string(out_.timeGaps.size()), std::to_string(kMaxWarnings)});
    }

    LasFile las_;
    const RawLogReadOptions& options_;
    RawLogFile out_;
};

LasReadOptions lasOptions(const RawLogReadOptions& options) {
    LasReadOptions o;
    o.encoding = options.encoding;
    o.decimalMark = options.decimalMark;
    o.progress = options.progress;
    return o;
}

}  // namespace

RawLogFile rawLogFromLas(LasFile&& las, const RawLogReadOptions& options) {
    return Profile(std::move(las), options).apply();
}

RawLogFile readRawLog(const std::string& path, const RawLogReadOptions& options) {
    return rawLogFromLas(readLas(path, lasOptions(options)), options);
}

RawLogFile parseRawLog(std::string_view bytes, const std::string& path,
                       const RawLogReadOptions& options) {
    return rawLogFromLas(parseLas(bytes, path, lasOptions(options)), options);
}

}  // namespace apsida::io
