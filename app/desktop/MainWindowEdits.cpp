// The main window's undoable edits (station overrides, settings, the well data), what an edit
// changed besides its own station, and the dialogs that make them.

#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QUndoStack>
#include <cmath>
#include <numbers>

#include "AllanDialog.h"
#include "Commands.h"
#include "CompanyDefaults.h"
#include "MainWindow.h"
#include "PlanDialog.h"
#include "SettingsDialog.h"
#include "WellDataDialog.h"
#include "core/base/Units.h"
#include "views/PlannedPath.h"
#include "views/RunView.h"
#include "views/StationTableModel.h"

namespace apsida::app {

void MainWindow::applyOverride(std::size_t station, const core::StationOverride& change,
                               const QString& what) {
    if (!document_.isOpen())
        return;
    auto overrides = document_.overrides();
    if (change.empty())
        overrides.erase(station);
    else
        overrides[station] = change;
    const auto log = document_.logPointer();
    const io::ProjectSettings settings = document_.settings();
    // Kept to compare the run after the job with the one before it (noteSideEffects).
    pendingEdit_ = PendingEdit{station, what, document_.processedPointer()};
    startJob(
        [log, settings, overrides](const core::ProgressCallback& p) {
            return reprocess(log, settings, overrides, p);
        },
        tr("Processing…"));
}

void MainWindow::applySettings(const io::ProjectSettings& settings) {
    if (!document_.isOpen())
        return;
    // Every setting is the processing's, the latitude too: the log is not read again.
    const auto log = document_.logPointer();
    const auto overrides = document_.overrides();
    pendingEdit_.reset();
    startJob(
        [log, settings, overrides](const core::ProgressCallback& p) {
            return reprocess(log, settings, overrides, p);
        },
        tr("Processing…"));
}

void MainWindow::noteSideEffects(const run::Run& before, const run::Run& after) {
    const std::size_t edited = pendingEdit_ ? pendingEdit_->station : 0;
    const QString what = pendingEdit_ ? pendingEdit_->what : QString();
    const auto& a = before.result.run.point.stations;
    const auto& b = after.result.run.point.stations;
    constexpr double kTolerance = 0.005 * core::units::kDegree;  // below the table's decimals
    std::set<std::size_t> changed;
    QStringList said;
    const auto deg = [](double rad) {
        return QString::number(core::units::radToDeg(rad), 'f', 2) + QStringLiteral("°");
    };
    for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
        if (i == edited)
            continue;
        const core::StationReport& x = a[i];
        const core::StationReport& y = b[i];
        QString how;
        if (x.ok != y.ok) {
            how = y.ok ? tr("solved again") : tr("now rejected");
        } else if (x.ok && x.result && y.result) {
            const auto& p = *x.result;
            const auto& q = *y.result;
            if (p.azimuthDefined && q.azimuthDefined &&
                std::abs(std::remainder(q.azimuth.value - p.azimuth.value,
                                        2.0 * std::numbers::pi)) > kTolerance)
                how = tr("azimuth %1 → %2").arg(deg(p.azimuth.value), deg(q.azimuth.value));
            else if (std::abs(q.inclination.value - p.inclination.value) > kTolerance)
                how = tr("inclination %1 → %2")
                          .arg(deg(p.inclination.value), deg(q.inclination.value));
            else if (p.formula != q.formula)
                how = tr("formula changed");
        }
        if (how.isEmpty())
            continue;
        changed.insert(i);
        if (said.size() < 3)
            said << tr("station %1 (%2)").arg(i + 1).arg(how);
    }
    changed_ = changed;
    model_->setChangedByEdit(changed, what);
    if (changed.empty())
        return;
    QString text = tr("%1 also changed %2").arg(what, said.join(QStringLiteral(", ")));
    if (changed.size() > 3)
        text += tr(" and %n more station(s)", nullptr, static_cast<int>(changed.size() - 3));
    status_->setText(text + QLatin1Char('.'));
}

void MainWindow::setStationFormula(std::size_t station, std::optional<core::FormulaPolicy> f) {
    const core::StationOverride before = document_.overrideOf(station);
    core::StationOverride after = before;
    after.formula = f;
    const QString text = tr("Formula of station %1").arg(station + 1);
    undo_->push(new StationOverrideCommand(
        station, before, after,
        [this, text](std::size_t s, const auto& o) { applyOverride(s, o, text); }, text));
}

void MainWindow::setStationExcluded(std::size_t station, bool excluded) {
    const core::StationOverride before = document_.overrideOf(station);
    core::StationOverride after = before;
    after.excluded = excluded;
    const QString text = excluded ? tr("Exclude station %1").arg(station + 1)
                                  : tr("Include station %1").arg(station + 1);
    undo_->push(new StationOverrideCommand(
        station, before, after,
        [this, text](std::size_t s, const auto& o) { applyOverride(s, o, text); }, text));
}

void MainWindow::setStationQuadrant(std::size_t station,
                                    std::optional<core::QuadrantChoice> quadrant) {
    const core::StationOverride before = document_.overrideOf(station);
    core::StationOverride after = before;
    after.quadrant = quadrant;
    const QString text = tr("Quadrant of station %1").arg(station + 1);
    undo_->push(new StationOverrideCommand(
        station, before, after,
        [this, text](std::size_t s, const auto& o) { applyOverride(s, o, text); }, text));
}

void MainWindow::setPositionExcluded(std::size_t station, std::size_t position, bool excluded) {
    const core::StationOverride before = document_.overrideOf(station);
    core::StationOverride after = before;
    auto& list = after.excludedPositions;
    list.erase(std::remove(list.begin(), list.end(), position), list.end());
    if (excluded)
        list.push_back(position);
    std::sort(list.begin(), list.end());
    const QString text = tr("Position %1 of station %2").arg(position + 1).arg(station + 1);
    undo_->push(new StationOverrideCommand(
        station, before, after,
        [this, text](std::size_t s, const auto& o) { applyOverride(s, o, text); }, text));
}

void MainWindow::setSettings(const io::ProjectSettings& settings, const QString& what) {
    undo_->push(new SettingsCommand(
        document_.settings(), settings, [this](const io::ProjectSettings& s) { applySettings(s); },
        what.isEmpty() ? tr("Processing settings") : what));
}

void MainWindow::settingsDialog() {
    if (!document_.isOpen())
        return;
    SettingsDialog dialog(document_.settings(), this);
    if (dialog.exec() == QDialog::Accepted && !(dialog.settings() == document_.settings()))
        setSettings(dialog.settings());
}

void MainWindow::wellDataDialog() {
    if (!document_.isOpen())
        return;
    WellDataDialog dialog(document_.settings(), document_.log(), this);
    dialog.setObjectName(QStringLiteral("wellDataDialog"));
    if (dialog.exec() == QDialog::Accepted && !(dialog.settings() == document_.settings()))
        setSettings(dialog.settings(), tr("Well and run data"));
}

void MainWindow::defaultsDialog() {
    CompanyDefaultsDialog dialog(CompanyDefaults::load(), this);
    dialog.setObjectName(QStringLiteral("companyDefaultsDialog"));
    if (dialog.exec() == QDialog::Accepted) {
        dialog.defaults().save();
        status_->setText(tr("Company defaults saved: they apply to the next log opened."));
    }
}

void MainWindow::askLatitude(const RunOutcome& outcome) {
    const QString name = QFileInfo(QString::fromStdString(outcome.log->path)).fileName();
    QInputDialog dialog(this);
    dialog.setObjectName(QStringLiteral("latitudeDialog"));
    dialog.setWindowTitle(tr("Latitude of the wellhead"));
    dialog.setLabelText(tr("%1 gives no latitude (~W LATI). The wellhead's latitude, which the "
                           "Earth's rate needs, in degrees (north positive):")
                            .arg(name));
    dialog.setInputMode(QInputDialog::DoubleInput);
    dialog.setDoubleRange(-90.0, 90.0);
    dialog.setDoubleDecimals(6);
    dialog.setDoubleValue(CompanyDefaults::rememberedLatitude().value_or(0.0));
    if (dialog.exec() != QDialog::Accepted) {
        status_->setText(tr("%1 not opened: it needs a latitude.").arg(name));
        pendingProjectPath_.clear();
        return;
    }
    const double latitude = dialog.doubleValue();
    CompanyDefaults::rememberLatitude(latitude);
    io::ProjectSettings settings = outcome.settings;
    settings.latitudeDeg = latitude;
    const auto log = outcome.log;
    const auto overrides = outcome.overrides;
    const QString project = outcome.projectPath;
    latitudeGiven_ = true;  // the open ends with an edit to save (onFinished)
    startJob(
        [log, settings, overrides, project](const core::ProgressCallback& p) {
            RunOutcome r = reprocess(log, settings, overrides, p);
            r.projectPath = project;
            return r;
        },
        tr("Processing %1…").arg(name));
}

void MainWindow::allanDialog() {
    // Not modal: the plot stays open beside the run.
    auto* dialog = new AllanDialog(this);
    dialog->setObjectName(QStringLiteral("allanDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setProperty("quiet", property("quiet"));
    dialog->show();
    if (document_.isOpen())
        dialog->setLog(document_.logPointer());
}

void MainWindow::planDialog() {
    if (!planDialog_) {
        planDialog_ = new PlanDialog(this);
        planDialog_->setObjectName(QStringLiteral("planDialog"));
        planDialog_->setProperty("quiet", property("quiet"));
        connect(planDialog_, &PlanDialog::planChanged, this, &MainWindow::planChanged);
        if (document_.isOpen() && document_.settings().latitudeDeg)
            planDialog_->setLatitude(*document_.settings().latitudeDeg);
    }
    if (document_.isOpen())
        planDialog_->setTool(document_.settings().tool);
    planDialog_->setRun(document_.isOpen() ? document_.processedPointer() : nullptr);
    planDialog_->show();
    planDialog_->raise();
}

void MainWindow::planChanged() {
    const bool has = planDialog_ && planDialog_->plan();
    if (showPlan_)
        showPlan_->setEnabled(has);
    if (closePlan_)
        closePlan_->setEnabled(has);
    showPlan(showPlan_ ? showPlan_->isChecked() : true);
}

void MainWindow::showPlan(bool show) {
    std::shared_ptr<const views::PlannedPath> path;
    if (show && planDialog_ && planDialog_->plan())
        path = std::make_shared<const views::PlannedPath>(
            views::plannedPath(planDialog_->rows(), *planDialog_->plan()));
    for (views::RunView* view : runViews())
        view->setPlan(path);
}

}  // namespace apsida::app
