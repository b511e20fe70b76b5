#pragma once
// Tools ▸ Allan deviation: a static record (a raw log of the probe standing still), one curve and
// the dwell bounds in; the log-log plot (views::AllanView) and the numbers out — the random walk,
// the bias instability, the advised dwell per position, the σ of one position mean, the time of a
// 5-position station and the notes. The computation is io::analyseStaticRecord, the very code of
// `apsida-cli allan`; a refused record shows the CLI's FILE:LINE message.

#include <QDialog>
#include <memory>
#include <optional>

#include "StaticStretch.h"
#include "io/StaticRecordAnalysis.h"

class QComboBox;
class QPushButton;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace apsida::views {
class AllanView;
}

namespace apsida::app {

class AllanDialog : public QDialog {
    Q_OBJECT
  public:
    explicit AllanDialog(QWidget* parent = nullptr);
    ~AllanDialog() override;

    /// Opens on a log already read (the main window's open log) and computes at once.
    void setLog(std::shared_ptr<const io::RawLogFile> log);
    /// Whether the record computed last is static (no frame turn, no depth move), and its longest
    /// static stretch; the dialog warns and offers the stretch when it is not.
    [[nodiscard]] const StaticCheck& staticCheck() const { return check_; }
    /// Computes on the longest static stretch only (the warning's button).
    bool computeStaticStretch();
    [[nodiscard]] bool onStretch() const { return onStretch_; }
    /// Fills the inputs (as the user would).
    void setInputs(const QString& path, io::StaticCurve curve, double minDwell, double maxDwell);
    /// Computes with the inputs shown, on the calling thread (O(N) per τ: 71 ms for a 24 h record
    /// at 10 Hz, docs/PERFORMANCE.md; reading the LAS takes longer). False on bad input: the
    /// message is shown in a box (unless the "quiet" property is set) and kept in errorText().
    bool compute();

    [[nodiscard]] const std::optional<io::StaticRecordAnalysis>& analysis() const {
        return analysis_;
    }
    [[nodiscard]] QString errorText() const { return error_; }
    [[nodiscard]] views::AllanView& view() { return *view_; }

  private:
    void browse();
    void showResult();
    void showError(const QString& message);
    bool analyse(const io::RawLogFile& file);

    QLineEdit* path_;
    QComboBox* curve_;
    QDoubleSpinBox* minDwell_;
    QDoubleSpinBox* maxDwell_;
    views::AllanView* view_;
    QLabel* randomWalkName_;
    QLabel* randomWalk_;
    QLabel* biasInstability_;
    QLabel* dwell_;
    QLabel* positionSigma_;
    QLabel* stationTime_;
    QLabel* notes_;
    QLabel* staticWarning_;
    QPushButton* useStretch_;
    std::shared_ptr<const io::RawLogFile> log_;  ///< the record computed last
    bool fromDocument_ = false;                  ///< log_ is the main window's open log
    StaticCheck check_;
    bool onStretch_ = false;
    std::optional<io::StaticRecordAnalysis> analysis_;
    QString error_;
};

}  // namespace apsida::app
