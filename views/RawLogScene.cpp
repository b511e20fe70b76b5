#include "RawLogScene.h"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkCharArray.h>
#include <vtkChartLegend.h>
#include <vtkChartMatrix.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPlot.h>
#include <vtkPlotArea.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>

#include <QCoreApplication>
#include <QString>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "ChartSupport.h"
#include "TextStyle.h"
#include "core/base/Decimation.h"
#include "core/base/RawLog.h"
#include "core/base/Units.h"
#include "core/segmentation/Segmentation.h"

namespace apsida::views {

namespace {

/// The scene's words, through Qt's translator (apsida_ru.ts, context apsida::views::RawLogScene).
struct Words {
    Q_DECLARE_TR_FUNCTIONS(apsida::views::RawLogScene)
};

struct CurveStyle {
    const char* name;  // the legend's, translated where drawn
    unsigned char r, g, b;
};
constexpr CurveStyle kStyles[kRawCurves] = {
    {QT_TRANSLATE_NOOP("apsida::views::RawLogScene", "gyro, deg/h"), 200, 40, 40},
    {QT_TRANSLATE_NOOP("apsida::views::RawLogScene", "frame angle, deg"), 40, 90, 200},
    {QT_TRANSLATE_NOOP("apsida::views::RawLogScene", "depth, m"), 30, 30, 30},
    {QT_TRANSLATE_NOOP("apsida::views::RawLogScene", "accel X, g"), 220, 90, 0},
    {QT_TRANSLATE_NOOP("apsida::views::RawLogScene", "accel Y, g"), 0, 150, 70},
    {QT_TRANSLATE_NOOP("apsida::views::RawLogScene", "accel Z, g"), 120, 50, 180},
    {QT_TRANSLATE_NOOP("apsida::views::RawLogScene", "temperature, C"), 160, 90, 30}};

struct ChartSpec {
    QString title;
    std::vector<RawCurve> curves;
};

}  // namespace

struct RawLogScene::Impl {
    std::shared_ptr<const core::RawLog> log;  // the curves: the log's own memory, not a copy
    std::span<const double> time;
    std::array<std::span<const double>, kRawCurves> values;  // SI, the log's; empty: not logged
    std::array<double, kRawCurves> scale{};                  // display units = scale × SI
    std::array<core::MinMaxIndex, kRawCurves> index;         // over values
    std::array<core::DecimatedSeries, kRawCurves> shown;
    std::array<vtkSmartPointer<vtkPlot>, kRawCurves> plots;  // also held by their charts
    std::vector<std::array<vtkPlotArea*, 2>> bands;          // each chart's stations, positions
    std::vector<vtkSmartPointer<vtkChartXY>> charts;         // top first
    std::vector<std::vector<RawCurve>> chartCurves;          // each chart's curves
    std::vector<std::array<double, 2>> chartRange;           // each chart's value range
    std::vector<std::vector<double>> ticks;                  // each value axis's ticks as last set
    vtkChartXY* depth = nullptr;
    double t0 = 0.0, t1 = 0.0;
    std::size_t buckets = 0;
};

RawLogScene::RawLogScene() : impl_(std::make_unique<Impl>()) {}
RawLogScene::~RawLogScene() = default;

void RawLogScene::clear() {
    Impl& d = *impl_;
    for (auto& chart : d.charts)
        chart->ClearPlots();
    d.time = {};
    d.values = {};
    d.log.reset();
    d.index = {};
    d.shown = {};
    d.plots = {};
    d.chartCurves.clear();
    d.chartRange.clear();
    d.bands.clear();
    d.ticks.clear();
    d.buckets = 0;
}

void RawLogScene::build(vtkChartMatrix* matrix, const core::RawLog& log,
                        const core::Segmentation& segmentation) {
    setLog(matrix, std::make_shared<const core::RawLog>(log));
    setSegmentation(segmentation);
}

void RawLogScene::setLog(vtkChartMatrix* matrix, std::shared_ptr<const core::RawLog> log) {
    clear();
    Impl& d = *impl_;
    d.log = std::move(log);
    const auto& s = d.log->samples;
    d.time = s.time;
    using core::units::kDegree;
    const std::pair<const std::vector<double>*, double> curves[kRawCurves] = {
        {&s.gyroRate, 1.0 / core::units::kDegreePerHour},
        {&s.frameAngle, 1.0 / kDegree},
        {&s.depth, -1.0},  // drawn downward, labelled positive
        {&s.accelX, 1.0},
        {&s.accelY, 1.0},
        {&s.accelZ, 1.0},
        {&s.temperature, 1.0}};
    for (std::size_t c = 0; c < kRawCurves; ++c) {
        d.scale[c] = curves[c].second;
        if (curves[c].first->size() == s.time.size())
            d.values[c] = *curves[c].first;
        // A scale > 0 keeps every sample's rank; −1 swaps the minimum and the maximum: the index
        // of the log's values finds the samples of the display's.
        d.index[c] = core::MinMaxIndex(d.values[c]);
    }

    std::vector<ChartSpec> specs = {
        {Words::tr("Gyro rate, deg/h"), {RawCurve::Gyro}},
        {Words::tr("Frame angle, deg"), {RawCurve::FrameAngle}},
        {Words::tr("Depth, m"), {RawCurve::Depth}},
        {Words::tr("Accelerometers, g"), {RawCurve::AccelX, RawCurve::AccelY, RawCurve::AccelZ}}};
    if (!d.values[6].empty())
        specs.push_back({Words::tr("Temperature, °C"), {RawCurve::Temperature}});

    const int n = static_cast<int>(specs.size());
    matrix->SetSize(vtkVector2i(1, n));
    matrix->SetGutter(vtkVector2f(20.0f, 12.0f));
    d.charts.clear();
    d.t0 = d.time.empty() ? 0.0 : d.time.front();
    d.t1 = d.time.empty() ? 1.0 : std::max(d.time.back(), d.t0 + 1e-3);
    for (int k = 0; k < n; ++k) {
        auto* chart = vtkChartXY::SafeDownCast(matrix->GetChart(vtkVector2i(0, n - 1 - k)));
        chart->ClearPlots();
        d.charts.emplace_back(chart);
        const ChartSpec& spec = specs[static_cast<std::size_t>(k)];

        // The y range of the chart's curves, fixed so that the shading fills it: from the index
        // (the scan of an infinite value's curve skips it).
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (RawCurve c : spec.curves) {
            const auto i = static_cast<std::size_t>(c);
            const auto [mn, mx] = d.index[i].extremes(0, d.values[i].size());
            if (mn == core::MinMaxIndex::npos)
                continue;
            const double a = d.scale[i] * d.values[i][mn], b = d.scale[i] * d.values[i][mx];
            if (std::isfinite(a) && std::isfinite(b)) {
                lo = std::min({lo, a, b});
                hi = std::max({hi, a, b});
                continue;
            }
            for (double v : d.values[i])
                if (std::isfinite(d.scale[i] * v)) {
                    lo = std::min(lo, d.scale[i] * v);
                    hi = std::max(hi, d.scale[i] * v);
                }
        }
        if (!(hi >= lo))
            lo = 0.0, hi = 1.0;
        const double pad = std::max(0.05 * (hi - lo), 1e-6 * std::max(1.0, std::abs(hi)));
        lo -= pad;
        hi += pad;

        d.chartCurves.push_back(spec.curves);
        d.chartRange.push_back({lo, hi});
        // The stations' and positions' bands under the curves, empty until setSegmentation.
        // Opaque: a translucent band drawn over itself where VTK split its polygon came out
        // darker on zoom.
        std::array<vtkPlotArea*, 2> bands{};
        for (int layer = 0; layer < 2; ++layer) {
            const unsigned char rgba[4] = {static_cast<unsigned char>(layer == 0 ? 226 : 200),
                                           static_cast<unsigned char>(layer == 0 ? 235 : 216),
                                           static_cast<unsigned char>(layer == 0 ? 249 : 243), 255};
            vtkPlotArea* area =
                chart::addArea(chart, "t", {}, {}, layer == 0 ? "station" : "position", {}, rgba);
            area->SetSelectable(false);
            area->SetLegendVisibility(false);
            bands[static_cast<std::size_t>(layer)] = area;
        }
        d.bands.push_back(bands);
        for (RawCurve c : spec.curves) {
            const auto i = static_cast<std::size_t>(c);
            vtkPlot* plot = chart->AddPlot(vtkChart::LINE);
            plot->SetColor(kStyles[i].r, kStyles[i].g, kStyles[i].b, 255);
            plot->SetWidth(1.5f);
            plot->SetLabel(Words::tr(kStyles[i].name).toStdString());  // the legend's text
            d.plots[i] = plot;
        }
        // The track's name in its legend, inside the plot: a rotated axis title longer than the
        // track ran into its neighbours'.
        if (spec.curves.size() == 1)
            d.plots[static_cast<std::size_t>(spec.curves.front())]->SetLabel(
                spec.title.toStdString());
        chart->SetShowLegend(true);
        chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
        chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
        chart->GetLegend()->GetLabelProperties()->SetFontSize(11);
        vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
        vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
        left->SetTitle("");
        left->SetBehavior(vtkAxis::FIXED);
        left->SetRange(lo, hi);
        bottom->SetBehavior(vtkAxis::FIXED);
        bottom->SetRange(d.t0, d.t1);
        // Time labels under the last track only: the tracks above keep the height.
        bottom->SetTitle(k == n - 1 ? Words::tr("Time, s").toStdString() : "");
        bottom->SetLabelsVisible(k == n - 1);
        for (vtkAxis* a : {left, bottom}) {
            a->GetTitleProperties()->SetFontSize(12);
            a->GetLabelProperties()->SetFontSize(11);
        }
        text::useFont(chart);
        if (spec.curves.front() == RawCurve::Depth)
            d.depth = chart;
    }
    labelValueAxes();
    update(d.t0, d.t1, 1000);
}

void RawLogScene::setSegmentation(const core::Segmentation& segmentation) {
    Impl& d = *impl_;
    for (std::size_t k = 0; k < d.charts.size(); ++k) {
        const auto [lo, hi] = d.chartRange[k];
        // Stations, then their positions, as bands over the whole height: one area each, no
        // masked points — between two bands the area runs at zero height (lo to lo), so it is
        // drawn as one quad strip. (vtkPlotArea 9.1 appends its masked points to a list it never
        // clears whenever an axis moves, and draws every segment once per entry: each pan step
        // made every later frame slower.)
        for (int layer = 0; layer < 2; ++layer) {
            std::vector<double> x, ylo, yhi;
            const auto band = [&](std::size_t b, std::size_t e) {
                if (d.time.empty() || b >= e || e > d.time.size())
                    return;
                const double ta = d.time[b], tb = d.time[e - 1];
                for (const auto& [t, top] :
                     {std::pair{ta, lo}, std::pair{ta, hi}, std::pair{tb, hi}, std::pair{tb, lo}}) {
                    x.push_back(t);
                    ylo.push_back(lo);
                    yhi.push_back(top);
                }
            };
            for (const auto& station : segmentation.stations) {
                if (layer == 0)
                    band(station.begin, station.end);
                else
                    for (const auto& p : station.positions)
                        band(p.begin, p.end);
            }
            chart::setAreaData(d.bands[k][static_cast<std::size_t>(layer)], "t", x, ylo,
                               layer == 0 ? "station" : "position", yhi);
        }
    }
}

void RawLogScene::labelValueAxes() {
    Impl& d = *impl_;
    d.ticks.resize(d.charts.size());
    for (std::size_t k = 0; k < d.charts.size(); ++k) {
        vtkAxis* left = d.charts[k]->GetAxis(vtkAxis::LEFT);
        // Called before every frame: the axis is set again only when its ticks change (new
        // ticks lay the chart out again, every label measured; a pan keeps them).
        const auto changed = [&](std::vector<double> ticks) {
            if (ticks == d.ticks[k])
                return false;
            d.ticks[k] = std::move(ticks);
            return true;
        };
        // The range shown (a wheel zooms the values too), a few round ticks of it: about one per
        // 32 pixels of the track's height, 2 to 5 (before the first layout, 4) — and never fewer
        // than three, so that a track of the window's (about 70 px) reads as a scale, not as two
        // ends (a round step can leave two: the count goes up until it gives three).
        const int* p1 = d.charts[k]->GetPoint1();
        const int* p2 = d.charts[k]->GetPoint2();
        const int height = p2[1] - p1[1];
        const int first = height > 10 ? std::clamp(height / 32, 2, 5) : 4;
        std::vector<double> ticks;
        int count = first;
        for (int c = first; c <= 10; ++c) {
            count = c;
            ticks = chart::niceTicks(left->GetMinimum(), left->GetMaximum(), c);
            if (ticks.size() >= 3)
                break;
        }
        if (d.charts[k] == d.depth) {
            if (changed(ticks))
                chart::labelDownward(left, count);
            continue;
        }
        if (!changed(ticks))
            continue;
        vtkNew<vtkDoubleArray> positions;
        vtkNew<vtkStringArray> labels;
        for (double t : ticks) {
            positions->InsertNextValue(t);
            char text[32];
            std::snprintf(text, sizeof text, "%g", t);
            labels->InsertNextValue(text);
        }
        left->SetCustomTickPositions(positions, labels);
    }
}

std::vector<std::string> RawLogScene::valueLabels(std::size_t k) const {
    const Impl& d = *impl_;
    std::vector<std::string> out;
    if (k >= d.ticks.size() || k >= d.charts.size())
        return out;
    for (double t : d.ticks[k]) {
        char text[32];
        std::snprintf(text, sizeof text, "%g", d.charts[k] == d.depth && t != 0.0 ? -t : t);
        out.emplace_back(text);
    }
    return out;
}

std::optional<std::size_t> RawLogScene::sampleAt(double t) const {
    const auto& time = impl_->time;
    if (time.empty())
        return std::nullopt;
    const auto it = std::lower_bound(time.begin(), time.end(), t);
    std::size_t i = static_cast<std::size_t>(it - time.begin());
    if (i == time.size())
        return i - 1;
    if (i > 0 && t - time[i - 1] < time[i] - t)
        --i;
    return i;
}

double RawLogScene::value(RawCurve curve, std::size_t sample) const {
    const auto c = static_cast<std::size_t>(curve);
    const auto& v = impl_->values[c];
    return sample < v.size() ? impl_->scale[c] * v[sample]
                             : std::numeric_limits<double>::quiet_NaN();
}

double RawLogScene::time(std::size_t sample) const {
    return sample < impl_->time.size() ? impl_->time[sample] : 0.0;
}

bool RawLogScene::update(double t0, double t1, std::size_t buckets) {
    Impl& d = *impl_;
    if (d.time.empty() || buckets == 0)
        return false;
    if (t0 == d.t0 && t1 == d.t1 && buckets == d.buckets)
        return false;
    d.t0 = t0;
    d.t1 = t1;
    d.buckets = buckets;
    // A bucket beyond each side, so that the lines run off the edges instead of stopping short.
    const double margin = (t1 - t0) / static_cast<double>(buckets);
    const auto i0 = static_cast<std::size_t>(
        std::lower_bound(d.time.begin(), d.time.end(), t0 - margin) - d.time.begin());
    const auto i1 = static_cast<std::size_t>(
        std::upper_bound(d.time.begin(), d.time.end(), t1 + margin) - d.time.begin());
    // The buckets' sample runs once for all curves (one time axis); a short range whole.
    const std::vector<std::size_t> starts = core::bucketStarts(d.time, i0, i1, buckets + 2);
    for (std::size_t c = 0; c < kRawCurves; ++c) {
        if (d.values[c].empty() || !d.plots[c])
            continue;
        d.shown[c] = starts.empty() ? core::decimateMinMax(d.time, d.index[c], i0, i1, buckets + 2)
                                    : core::decimateRuns(d.time, d.index[c], starts, i1);
        if (d.scale[c] != 1.0)
            for (double& v : d.shown[c].value)
                v *= d.scale[c];
        vtkNew<vtkTable> table;
        chart::addColumn(table, "t", d.shown[c].time);
        chart::addColumn(table, "value", d.shown[c].value);
        d.plots[c]->SetInputData(table, 0, 1);
    }
    return true;
}

const core::DecimatedSeries& RawLogScene::displayed(RawCurve curve) const {
    return impl_->shown[static_cast<std::size_t>(curve)];
}

std::array<double, 2> RawLogScene::fullRange() const {
    const auto& t = impl_->time;
    return t.empty() ? std::array<double, 2>{0.0, 1.0} : std::array<double, 2>{t.front(), t.back()};
}

std::size_t RawLogScene::chartCount() const {
    return impl_->charts.size();
}

vtkChartXY* RawLogScene::chart(std::size_t topFirst) const {
    return impl_->charts.at(topFirst);
}

vtkChartXY* RawLogScene::depthChart() const {
    return impl_->depth;
}

}  // namespace apsida::views
