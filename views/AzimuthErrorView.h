#pragma once
// The azimuth error of a run against MD (AzimuthErrorScene): the stations' predicted σ_A by
// formula and the continuous σ envelope above, the in-run/out-run azimuth differences with their
// acceptance band and, with a truth file beside the log, the actual errors in their ±σ band
// below; both charts zoom and pan together along MD.

#include <memory>
#include <vector>

#include "AzimuthErrorScene.h"
#include "RunView.h"
#include "io/TruthTable.h"

namespace apsida::views {

class AzimuthErrorView : public RunView {
    Q_OBJECT
  public:
    explicit AzimuthErrorView(QWidget* parent = nullptr);
    ~AzimuthErrorView() override;

    void setRun(const core::ProcessedRun& run, const core::RawLog& log) override;
    void clear() override;

    /// The truth beside the log (run::Run::truth), for the runs set after it; empty: none.
    void setTruth(std::vector<io::TruthPoint> truth);

    [[nodiscard]] const AzimuthErrorScene::Counts& counts() const;

    /// Shows MD from..to [m] in both charts (as a zoom does; the tests' and a script's way).
    void setMdRange(double from, double to);

  private:
    void layOut(bool withComparison);

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apsida::views
