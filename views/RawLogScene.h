#pragma once
// Builds the raw log's stacked charts against time (one chart per quantity, top to bottom: gyro
// rate °/h, frame angle °, cable depth downward m, the three accelerometers g0, temperature °C),
// with the detected stations (light) and their positions (darker) shaded. Curves are decimated
// min/max per pixel bucket (core::decimateMinMax) and re-decimated for the visible time range
// from a min/max index of each curve (core::MinMaxIndex: a bucket's extremes in O(log n), the
// same points as the scan), so a 6-hour 100 Hz log pans at full frame rate. Keeps the log for
// that (shared with the window's document, or its own copy), and scales to display units only
// what it draws.

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

class vtkChartMatrix;
class vtkChartXY;

namespace apsida::core {
struct RawLog;
struct Segmentation;
struct DecimatedSeries;
}  // namespace apsida::core

namespace apsida::views {

enum class RawCurve { Gyro, FrameAngle, Depth, AccelX, AccelY, AccelZ, Temperature };
inline constexpr std::size_t kRawCurves = 7;

class RawLogScene {
  public:
    RawLogScene();
    ~RawLogScene();
    RawLogScene(const RawLogScene&) = delete;
    RawLogScene& operator=(const RawLogScene&) = delete;

    /// Lays the charts out in the matrix (replacing what was there) and draws the whole log:
    /// setLog of a copy of the log, then setSegmentation.
    void build(vtkChartMatrix* matrix, const core::RawLog& log,
               const core::Segmentation& segmentation);
    /// The curves alone (no shading yet), the whole log: what the window shows while the log is
    /// processed. The scene keeps the log (its curves are drawn from the log's own memory).
    void setLog(vtkChartMatrix* matrix, std::shared_ptr<const core::RawLog> log);
    /// Shades the stations and positions of the log given to setLog (replacing any shading);
    /// the curves, their copies and the range shown stay.
    void setSegmentation(const core::Segmentation& segmentation);
    void clear();

    /// Re-decimates every curve for [t0, t1] into `buckets` buckets when the range or the
    /// bucket count changed; true if it did.
    bool update(double t0, double t1, std::size_t buckets);

    /// The series on display (in display units: °/h, °, m as −depth, g0, °C).
    [[nodiscard]] const core::DecimatedSeries& displayed(RawCurve curve) const;
    /// The log's time span [s].
    [[nodiscard]] std::array<double, 2> fullRange() const;
    /// The charts, top first (for the view's axis linking).
    [[nodiscard]] std::size_t chartCount() const;
    [[nodiscard]] vtkChartXY* chart(std::size_t topFirst) const;
    /// The depth chart, whose axis is labelled positive downward.
    [[nodiscard]] vtkChartXY* depthChart() const;
    /// Sets each chart's value axis to a few round ticks of its range (the depth's positive
    /// downward); at least three per track.
    void labelValueAxes();
    /// The labels labelValueAxes gave chart `topFirst`'s value axis (the depth's positive), in
    /// the order of their ticks; empty before the first frame.
    [[nodiscard]] std::vector<std::string> valueLabels(std::size_t topFirst) const;
    /// The sample nearest time t, none without samples; a curve's value there in display units
    /// (NaN where missing or not logged).
    [[nodiscard]] std::optional<std::size_t> sampleAt(double t) const;
    [[nodiscard]] double value(RawCurve curve, std::size_t sample) const;
    [[nodiscard]] double time(std::size_t sample) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apsida::views
