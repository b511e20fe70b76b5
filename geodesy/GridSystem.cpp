#include "GridSystem.h"

#include <GeographicLib/Math.hpp>
#include <GeographicLib/UTMUPS.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

namespace apsida::geodesy {

namespace {

using GeographicLib::UTMUPS;

// EPSG's numbering of the national Gauss–Krüger zones: base + zone number.
constexpr int kSk42EpsgBase = 28400;     // EPSG:28402 "Pulkovo 1942 / Gauss-Kruger zone 2"
constexpr int kGsk2011EpsgBase = 20900;  // EPSG:20904 "GSK-2011 / Gauss-Kruger zone 4"
constexpr double kGaussKrugerZoneWidthDeg = 6.0;

constexpr std::string_view kExpected =
    "expected utm, utm:ZONE[N|S], gk-sk42[:ZONE], gk-gsk2011[:ZONE] or EPSG:CODE";

std::string lower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(), [](char c) {
        return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    });
    return out;
}

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos)
        return {};
    const auto last = s.find_last_not_of(" \t\r\n");
    return s.substr(first, last - first + 1);
}

/// A whole decimal integer (digits only), or nothing.
std::optional<int> integer(std::string_view s) {
    if (s.empty() || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return std::nullopt;
    int value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc{} || end != s.data() + s.size())
        return std::nullopt;
    return value;
}

core::Error error(std::string_view text, std::string_view what) {
    return core::Error{"grid system '" + std::string(text) + "': " + std::string(what)};
}

core::Result<GridSystem> gaussKruger(GridSystem::Kind kind, std::optional<int> zone) {
    const bool sk42 = kind == GridSystem::Kind::GaussKrugerSk42;
    const int first = sk42 ? GridSystem::kSk42FirstZone : GridSystem::kGsk2011FirstZone;
    const int last = sk42 ? GridSystem::kSk42LastZone : GridSystem::kGsk2011LastZone;
    if (zone && (*zone < first || *zone > last)) {
        return core::Error{std::string(sk42 ? "SK-42" : "GSK-2011") + " Gauss-Kruger zone " +
                           std::to_string(*zone) + " is not one of EPSG's zones " +
                           std::to_string(first) + "…" + std::to_string(last)};
    }
    return sk42 ? GridSystem::gaussKrugerSk42(zone) : GridSystem::gaussKrugerGsk2011(zone);
}

}  // namespace

core::Result<GridSystem> GridSystem::utm(std::optional<int> zone, Hemisphere hemisphere) {
    if (zone && (*zone < UTMUPS::MINUTMZONE || *zone > UTMUPS::MAXUTMZONE)) {
        return core::Error{"UTM zone " + std::to_string(*zone) + " is not in " +
                           std::to_string(UTMUPS::MINUTMZONE) + "…" +
                           std::to_string(UTMUPS::MAXUTMZONE)};
    }
    return GridSystem(Kind::Utm, zone, hemisphere, 0);
}

core::Result<GridSystem> GridSystem::gaussKrugerSk42(std::optional<int> zone) {
    if (zone && (*zone < kSk42FirstZone || *zone > kSk42LastZone))
        return gaussKruger(Kind::GaussKrugerSk42, zone);
    return GridSystem(Kind::GaussKrugerSk42, zone, Hemisphere::North, 0);
}

core::Result<GridSystem> GridSystem::gaussKrugerGsk2011(std::optional<int> zone) {
    if (zone && (*zone < kGsk2011FirstZone || *zone > kGsk2011LastZone))
        return gaussKruger(Kind::GaussKrugerGsk2011, zone);
    return GridSystem(Kind::GaussKrugerGsk2011, zone, Hemisphere::North, 0);
}

core::Result<GridSystem> GridSystem::epsg(int code) {
    if (code <= 0)
        return core::Error{"EPSG code " + std::to_string(code) + " is not positive"};
    return GridSystem(Kind::Epsg, std::nullopt, Hemisphere::FromLatitude, code);
}

std::optional<int> GridSystem::epsgCode() const {
    switch (kind_) {
        case Kind::Epsg:
            return code_;
        case Kind::GaussKrugerSk42:
            return zone_ ? std::optional(kSk42EpsgBase + *zone_) : std::nullopt;
        case Kind::GaussKrugerGsk2011:
            return zone_ ? std::optional(kGsk2011EpsgBase + *zone_) : std::nullopt;
        case Kind::Utm:
            if (!zone_ || hemisphere_ == Hemisphere::FromLatitude)
                return std::nullopt;
            return UTMUPS::EncodeEPSG(*zone_, hemisphere_ == Hemisphere::North);
    }
    return std::nullopt;
}

core::Result<GridSystem> GridSystem::forSite(double latitude, double longitude) const {
    if (!std::isfinite(latitude) || !std::isfinite(longitude) ||
        std::abs(latitude) > std::numbers::pi / 2) {
        return core::Error{"the wellhead's latitude and longitude are not valid coordinates"};
    }
    const double latDeg = latitude / GeographicLib::Math::degree();
    const double lonDeg = longitude / GeographicLib::Math::degree();
    GridSystem out = *this;
    switch (kind_) {
        case Kind::Epsg:
            return out;
        case Kind::Utm:
            if (!out.zone_)
                out.zone_ = UTMUPS::StandardZone(latDeg, lonDeg, UTMUPS::UTM);
            if (out.hemisphere_ == Hemisphere::FromLatitude)
                out.hemisphere_ = latDeg >= 0 ? Hemisphere::North : Hemisphere::South;
            return out;
        case Kind::GaussKrugerSk42:
        case Kind::GaussKrugerGsk2011:
            if (!out.zone_) {
                double lon360 = std::fmod(lonDeg, 360.0);
                if (lon360 < 0)
                    lon360 += 360.0;
                const int zone =
                    static_cast<int>(std::floor(lon360 / kGaussKrugerZoneWidthDeg)) + 1;
                auto checked = gaussKruger(kind_, zone);
                if (!checked) {
                    return core::Error{"the wellhead's longitude falls in Gauss-Kruger zone " +
                                       std::to_string(zone) + ": " + checked.error()};
                }
                out.zone_ = zone;
            }
            return out;
    }
    return out;
}

std::string GridSystem::text() const {
    // Appended, not `":" + to_string(…)`: GCC 12 warns falsely (-Wrestrict) on that form.
    const auto zoneText = [&] {
        std::string s;
        if (zone_) {
            s += ':';
            s += std::to_string(*zone_);
        }
        return s;
    };
    switch (kind_) {
        case Kind::Epsg:
            return "EPSG:" + std::to_string(code_);
        case Kind::GaussKrugerSk42:
            return std::string("gk-sk42") + zoneText();
        case Kind::GaussKrugerGsk2011:
            return std::string("gk-gsk2011") + zoneText();
        case Kind::Utm: {
            std::string s = "utm";
            s += zoneText();
            if (zone_ && hemisphere_ != Hemisphere::FromLatitude)
                s += hemisphere_ == Hemisphere::North ? "N" : "S";
            return s;
        }
    }
    return {};
}

core::Result<GridSystem> GridSystem::parse(std::string_view rawText) {
    const std::string_view text = trim(rawText);
    const std::string s = lower(text);
    const auto colon = s.find(':');
    const std::string head = s.substr(0, colon);
    const bool hasArgument = colon != std::string::npos;
    const std::string_view argument =
        hasArgument ? std::string_view(s).substr(colon + 1) : std::string_view();
    if (hasArgument && argument.empty())
        return error(text, "nothing after ':'; " + std::string(kExpected));

    if (head == "utm") {
        if (!hasArgument)
            return utm();
        Hemisphere hemisphere = Hemisphere::FromLatitude;
        std::string_view digits = argument;
        if (digits.back() == 'n' || digits.back() == 's') {
            hemisphere = digits.back() == 'n' ? Hemisphere::North : Hemisphere::South;
            digits.remove_suffix(1);
        }
        const auto zone = integer(digits);
        if (!zone)
            return error(text, "the UTM zone must be a number 1…60 with an optional N or S");
        auto system = utm(zone, hemisphere);
        if (!system)
            return error(text, system.error());
        return system;
    }
    if (head == "gk-sk42" || head == "gk-gsk2011") {
        const Kind kind = head == "gk-sk42" ? Kind::GaussKrugerSk42 : Kind::GaussKrugerGsk2011;
        if (!hasArgument)
            return gaussKruger(kind, std::nullopt);
        const auto zone = integer(argument);
        if (!zone)
            return error(text, "the Gauss-Kruger zone must be a number");
        auto system = gaussKruger(kind, zone);
        if (!system)
            return error(text, system.error());
        return system;
    }
    if (head == "epsg") {
        const auto code = hasArgument ? integer(argument) : std::nullopt;
        if (!code || *code <= 0)
            return error(text, "EPSG needs a positive code, as in EPSG:28413");
        return epsg(*code);
    }
    if (text.empty())
        return core::Error{"no grid system given; " + std::string(kExpected)};
    return error(text, "unknown; " + std::string(kExpected));
}

}  // namespace apsida::geodesy
