#pragma once
// The Allan deviation of a static record (AllanScene): one log-log chart with the white-noise
// line, the bias-instability floor and the advised dwell. Fed by the analysis the CLI prints
// (io::analyseStaticRecord); zooms and pans like the other charts.

#include <memory>

#include "AllanScene.h"
#include "VtkView.h"

namespace apsida::views {

class AllanView : public VtkView {
    Q_OBJECT
  public:
    explicit AllanView(QWidget* parent = nullptr);
    ~AllanView() override;

    /// Rebuilds the plot (the analysis is only read during the call).
    void setAnalysis(const io::StaticRecordAnalysis& analysis);
    /// Empties the plot.
    void clear();

    [[nodiscard]] const AllanScene::Counts& counts() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apsida::views
