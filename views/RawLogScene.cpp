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
    std::vector<double> time;
    std::array<std::vector<double>, kRawCurves> values;  // display units; empty: not logged
    std::array<core::DecimatedSeries, kRawCurves> shown;
    std::array<vtkPlot*, kRawCurves> plots{};         // owned by their charts
    std::vector<vtkSmartPointer<vtkChartXY>> charts;  // top first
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
    d.time.clear();
    for (auto& v : d.values)
        v.clear();
    d.shown = {};
    d.plots = {};
    d.buckets = 0;
}

void RawLogScene::build(vtkChartMatrix* matrix, const core::RawLog& log,
                        const core::Segmentation& segmentation) {
    clear();
    Impl& d = *impl_;
    const auto& s = log.samples;
    d.time = s.time;
    const auto convert = [](const std::vector<double>& in, double scale) {
        std::vector<double> out(in.size());
        std::transform(in.begin(), in.end(), out.begin(), [scale](double v) { return v * scale; });
        return out;
    };
    using core::units::kDegree;
    d.values[0] = convert(s.gyroRate, 1.0 / core::units::kDegreePerHour);
    d.values[1] = convert(s.frameAngle, 1.0 / kDegree);
    d.values[2] = convert(s.depth, -1.0);  // drawn downward, labelled positive
    d.values[3] = s.accelX;
    d.values[4] = s.accelY;
    d.values[5] = s.accelZ;
    if (s.temperature.size() == s.time.size())
        d.values[6] = s.temperature;

    std::vector<ChartSpec> specs = {
        {Words::tr("Gyro rate, deg/h"), {RawCurve::Gyro}},
        {Words::tr("Frame angle, deg"), {RawCurve::FrameAngle}},
        {Words::tr("Depth, m"), {RawCurve::Depth}},
        {Words::tr("Accelerometers, g"), {RawCurve::AccelX, RawCurve::AccelY, RawCurve::AccelZ}}};
    if (!d.values[6].empty())
        specs.push_back({Words::tr("Temperature, C"), {RawCurve::Temperature}});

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

        // The y range of the chart's curves, fixed so that the shading fills it.
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (RawCurve c : spec.curves)
            for (double v : d.values[static_cast<std::size_t>(c)])
                if (std::isfinite(v)) {
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
        if (!(hi >= lo))
            lo = 0.0, hi = 1.0;
        const double pad = std::max(0.05 * (hi - lo), 1e-6 * std::max(1.0, std::abs(hi)));
        lo -= pad;
        hi += pad;

        // Stations, then their positions, as bands over the whole height.
        for (int layer = 0; layer < 2; ++layer) {
            std::vector<double> x, ylo, yhi;
            std::vector<char> valid;
            const auto band = [&](std::size_t b, std::size_t e) {
                if (d.time.empty() || b >= e || e > d.time.size())
                    return;
                for (double t : {d.time[b], d.time[e - 1]}) {
                    x.push_back(t);
                    ylo.push_back(lo);
                    yhi.push_back(hi);
                    valid.push_back(1);
                }
                x.push_back(d.time[e - 1]);  // a masked point ends the band
                ylo.push_back(lo);
                yhi.push_back(hi);
                valid.push_back(0);
            };
            for (const auto& station : segmentation.stations) {
                if (layer == 0)
                    band(station.begin, station.end);
                else
                    for (const auto& p : station.positions)
                        band(p.begin, p.end);
            }
            if (x.empty())
                continue;
            // Opaque: a translucent band drawn over itself where VTK splits its polygon (it
            // does so at the visible range's edges) came out darker on zoom.
            const unsigned char rgba[4] = {static_cast<unsigned char>(layer == 0 ? 226 : 200),
                                           static_cast<unsigned char>(layer == 0 ? 235 : 216),
                                           static_cast<unsigned char>(layer == 0 ? 249 : 243), 255};
            vtkPlotArea* area = chart::addMaskedArea(
                chart, "t", x, ylo, layer == 0 ? "station" : "position", yhi, valid, rgba);
            area->SetSelectable(false);
            area->SetLegendVisibility(false);
        }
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

void RawLogScene::labelValueAxes() {
    Impl& d = *impl_;
    for (std::size_t k = 0; k < d.charts.size(); ++k) {
        vtkAxis* left = d.charts[k]->GetAxis(vtkAxis::LEFT);
        if (d.charts[k] == d.depth) {
            const int h = d.charts[k]->GetPoint2()[1] - d.charts[k]->GetPoint1()[1];
            chart::labelDownward(left, h > 10 ? std::clamp(h / 32, 2, 5) : 4);
            continue;
        }
        // The range shown (a wheel zooms the values too), a few round ticks of it: about one per
        // 32 pixels of the track's height, 2 to 5 (before the first layout, 4).
        const int* p1 = d.charts[k]->GetPoint1();
        const int* p2 = d.charts[k]->GetPoint2();
        const int height = p2[1] - p1[1];
        const int count = height > 10 ? std::clamp(height / 32, 2, 5) : 4;
        // At least two ticks (three on a track of 90 px or more): a round step can leave one.
        const std::size_t least = height >= 90 || height <= 10 ? 3 : 2;
        std::vector<double> ticks;
        for (int c = count; c <= 10 && ticks.size() < least; ++c)
            ticks = chart::niceTicks(left->GetMinimum(), left->GetMaximum(), c);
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
    const auto& v = impl_->values[static_cast<std::size_t>(curve)];
    return sample < v.size() ? v[sample] : std::numeric_limits<double>::quiet_NaN();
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
    const std::span<const double> time(d.time.data() + i0, i1 - i0);
    for (std::size_t c = 0; c < kRawCurves; ++c) {
        if (d.values[c].empty() || !d.plots[c])
            continue;
        d.shown[c] = core::decimateMinMax(
            time, std::span<const double>(d.values[c].data() + i0, i1 - i0), buckets + 2);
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
