#pragma once
// The run at a glance, beside the views: stations solved and rejected, every continuous span with
// its closure (misfit ± σ, the initial-azimuth correction, σ_A at its end), the in-run/out-run
// verdict, the QC and warning counts, and the 95 % horizontal ellipse and TVD interval at TD
// (ProcessedRun::accuracy.back(), the CLI's and the passport's statement). Plain labels, one row
// each, word-wrapped; their object names say what they hold (for the tests).

#include <QWidget>

class QFormLayout;
class QLabel;

namespace apsida::core {
struct ProcessedRun;
}

namespace apsida::views {

class RunSummaryPanel : public QWidget {
    Q_OBJECT
  public:
    explicit RunSummaryPanel(QWidget* parent = nullptr);

    /// Fills the rows from the run; `warnings` is the number of the run's messages.
    void setRun(const core::ProcessedRun& run, std::size_t warnings);
    void clear();

    /// The value of a row by its name (stations, spans, inout, qc, warnings, ellipse, tvd).
    [[nodiscard]] QString text(const QString& row) const;

  private:
    QLabel* value(const char* name);
    QFormLayout* form_;
};

}  // namespace apsida::views
