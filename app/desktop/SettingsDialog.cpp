#include "SettingsDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QVBoxLayout>

#include "ToolModelEditor.h"

namespace apsida::app {

SettingsDialog::SettingsDialog(const io::ProjectSettings& s, QWidget* parent)
    : QDialog(parent), initial_(s) {
    setWindowTitle(tr("Processing settings"));
    auto* form = new QFormLayout;
    estimator_ = new QComboBox;
    estimator_->addItem(tr("least squares (lsq)"), QStringLiteral("lsq"));
    estimator_->addItem(tr("corrected closed form"), QStringLiteral("corrected"));
    estimator_->addItem(tr("the paper's closed form"), QStringLiteral("paper"));
    estimator_->setCurrentIndex(
        estimator_->findData(QString::fromUtf8(core::toString(s.estimator).data())));
    form->addRow(tr("Estimator"), estimator_);

    formula_ = new QComboBox;
    formula_->addItem(tr("auto: smaller σ of sin and tg"), QStringLiteral("auto"));
    formula_->addItem(tr("rule: the paper's rule"), QStringLiteral("rule"));
    formula_->addItem(QStringLiteral("sin"), QStringLiteral("sin"));
    formula_->addItem(QStringLiteral("tg"), QStringLiteral("tg"));
    formula_->addItem(tr("ml: maximum likelihood"), QStringLiteral("ml"));
    formula_->setCurrentIndex(
        formula_->findData(QString::fromUtf8(core::toString(s.formula).data())));
    form->addRow(tr("Azimuth formula"), formula_);

    dogleg_ = new QComboBox;
    dogleg_->addItem(tr("°/10 m"), 10);
    dogleg_->addItem(tr("°/30 m"), 30);
    dogleg_->setCurrentIndex(s.doglegPer == 30 ? 1 : 0);
    form->addRow(tr("Dogleg severity"), dogleg_);

    step_ = new QDoubleSpinBox;
    step_->setRange(0.1, 1000.0);
    step_->setSuffix(tr(" m"));
    step_->setValue(s.step);
    form->addRow(tr("Output step of continuous spans"), step_);

    openEnded_ = new QCheckBox(tr("do not close continuous spans on the next station"));
    openEnded_->setChecked(s.openEnded);
    form->addRow(tr("Continuous spans"), openEnded_);

    tool_ = new ToolModelEditor(s.tool);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout;
    layout->addLayout(form);
    layout->addWidget(tool_);
    layout->addWidget(buttons);
    setLayout(layout);
}

io::ProjectSettings SettingsDialog::settings() const {
    io::ProjectSettings s = initial_;
    s.estimator =
        *core::rateEstimatorFromString(estimator_->currentData().toString().toStdString());
    s.formula = *core::formulaPolicyFromString(formula_->currentData().toString().toStdString());
    s.doglegPer = dogleg_->currentData().toInt();
    s.step = step_->value();
    s.openEnded = openEnded_->isChecked();
    s.tool = tool_->tool();
    return s;
}

}  // namespace apsida::app
