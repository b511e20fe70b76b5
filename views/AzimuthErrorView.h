#pragma once
// The azimuth error of a run against MD (AzimuthErrorScene): the stations' predicted σ_A by
// formula and the continuous σ envelope above, the in-run/out-run azimuth differences with their
// acceptance band below; both charts zoom and pan together along MD.

#include <memory>

#include "AzimuthErrorScene.h"
#include "RunView.h"

namespace apsida::views {

class AzimuthErrorView : public RunView {
    Q_OBJECT
  public:
    explicit AzimuthErrorView(QWidget* parent = nullptr);
    ~AzimuthErrorView() override;

    void setRun(const core::ProcessedRun& run, const core::RawLog& log) override;
    void clear() override;

    [[nodiscard]] const AzimuthErrorScene::Counts& counts() const;

  private:
    void layOut(bool withComparison);

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apsida::views
