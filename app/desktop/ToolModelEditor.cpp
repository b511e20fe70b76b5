#include "ToolModelEditor.h"

#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "io/InputError.h"
#include "io/ToolModelFile.h"

namespace apsida::app {

namespace {

/// Decimals enough for the data sheet's smallest value of each magnitude.
int decimalsFor(double value) {
    if (value == 0.0 || value >= 10.0)
        return 2;
    const int d = 2 - static_cast<int>(std::floor(std::log10(std::abs(value))));
    return std::clamp(d, 2, 7);
}

}  // namespace

QString ToolModelEditor::labelOf(const std::string& section, const std::string& key) {
    const std::string k = section + "/" + key;
    if (k == "gyro/arw_deg_per_sqrt_h")
        return tr("Gyro angle random walk, °/√h");
    if (k == "gyro/bias_deg_per_h")
        return tr("Gyro bias (run to run), °/h");
    if (k == "gyro/trend_deg_per_h_per_h")
        return tr("Gyro bias trend, °/h per hour");
    if (k == "gyro/instability_deg_per_h")
        return tr("Gyro bias instability (Gauss–Markov σ), °/h");
    if (k == "gyro/instability_tau_s")
        return tr("Its correlation time τ, s");
    if (k == "gyro/temperature_coefficient_deg_per_h_per_degc")
        return tr("Gyro bias temperature coefficient, °/h per °C");
    if (k == "gyro/reference_temperature_degc")
        return tr("About the temperature, °C");
    if (k == "gyro/g_sensitivity_deg_per_h_per_g")
        return tr("Gyro g-sensitivity residual per axis, °/h per g");
    if (k == "gyro/scale_factor_ppm")
        return tr("Gyro scale factor, ppm");
    if (k == "gyro/misalignment_y_deg")
        return tr("Gyro input axis misalignment towards y, °");
    if (k == "gyro/misalignment_z_deg")
        return tr("Gyro input axis misalignment towards z, °");
    if (k == "accelerometers/bias_g")
        return tr("Accelerometer bias per axis, g");
    if (k == "accelerometers/noise_g")
        return tr("Accelerometer noise per sample, g");
    if (k == "accelerometers/scale_factor_ppm")
        return tr("Accelerometer scale factor per axis, ppm");
    if (k == "frame/indexing_deg")
        return tr("Frame indexing per position, °");
    if (k == "frame/quantum_deg")
        return tr("Frame angle sensor step, °");
    if (k == "depth/scale_factor_ppm")
        return tr("Cable depth scale factor, ppm");
    if (k == "depth/offset_m")
        return tr("Cable depth offset, m");
    if (k == "/latitude_sigma_deg")
        return tr("Wellhead latitude, °");
    if (k == "limits/turn_time_s")
        return tr("Frame turn of 90°, s");
    if (k == "limits/settle_time_s")
        return tr("Settling after a turn, s");
    if (k == "limits/min_dwell_s")
        return tr("Shortest dwell per position, s");
    if (k == "limits/max_dwell_s")
        return tr("Longest dwell per position, s");
    if (k == "limits/min_speed_m_per_s")
        return tr("Slowest logging speed, m/s");
    if (k == "limits/max_speed_m_per_s")
        return tr("Fastest logging speed, m/s");
    if (k == "limits/sample_rate_hz")
        return tr("Sampling rate, Hz");
    return QString::fromStdString(k);  // a key added to io without a label: shown as it is
}

ToolModelEditor::ToolModelEditor(const core::ToolModel& tool, QWidget* parent)
    : QGroupBox(tr("Tool model (1σ of the data sheet; the tool's limits)"), parent) {
    auto* outer = new QVBoxLayout;
    auto* top = new QFormLayout;
    name_ = new QLineEdit;
    top->addRow(tr("Name"), name_);
    outer->addLayout(top);

    auto* inner = new QWidget;
    auto* form = new QFormLayout(inner);
    for (const io::ToolModelEntry& e : io::toolModelEntries(tool)) {
        auto* spin = new QDoubleSpinBox;
        spin->setDecimals(decimalsFor(e.value));
        // A correlation time, a dwell, a speed or a rate of zero would divide by zero in the
        // budget: the file refuses it (io/ToolModelFile), the dialog does not offer it.
        const bool positive = e.key == "instability_tau_s" || e.key == "sample_rate_hz" ||
                              e.key == "min_dwell_s" || e.key == "max_dwell_s" ||
                              e.key == "min_speed_m_per_s" || e.key == "max_speed_m_per_s";
        spin->setRange(positive ? std::pow(10.0, -spin->decimals()) : 0.0, 1e6);
        spin->setSingleStep(std::pow(10.0, -spin->decimals() + 1));
        spin->setObjectName(QString::fromStdString(e.section + "/" + e.key));
        form->addRow(labelOf(e.section, e.key), spin);
        values_.push_back(spin);
    }
    auto* scroll = new QScrollArea;
    scroll->setWidget(inner);
    scroll->setWidgetResizable(true);
    scroll->setMinimumHeight(260);
    outer->addWidget(scroll);

    auto* buttons = new QHBoxLayout;
    auto* load = new QPushButton(tr("Load…"));
    auto* save = new QPushButton(tr("Save as…"));
    auto* reset = new QPushButton(tr("Data sheet defaults"));
    buttons->addWidget(load);
    buttons->addWidget(save);
    buttons->addWidget(reset);
    buttons->addStretch();
    outer->addLayout(buttons);
    setLayout(outer);
    connect(load, &QPushButton::clicked, this, &ToolModelEditor::load);
    connect(save, &QPushButton::clicked, this, &ToolModelEditor::save);
    connect(reset, &QPushButton::clicked, this, [this] { setTool(core::defaultToolModel()); });
    setTool(tool);
}

void ToolModelEditor::setTool(const core::ToolModel& tool) {
    name_->setText(QString::fromStdString(tool.name));
    const std::vector<io::ToolModelEntry> entries = io::toolModelEntries(tool);
    for (std::size_t i = 0; i < entries.size() && i < values_.size(); ++i)
        values_[i]->setValue(entries[i].value);
}

core::ToolModel ToolModelEditor::tool() const {
    core::ToolModel t = core::defaultToolModel();
    t.name = name_->text().trimmed().toStdString();
    const std::vector<io::ToolModelEntry> entries = io::toolModelEntries(t);
    for (std::size_t i = 0; i < entries.size() && i < values_.size(); ++i)
        io::setToolModelEntry(t, entries[i].section, entries[i].key, values_[i]->value());
    return t;
}

void ToolModelEditor::load() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load a tool model"), QString(),
                                                      tr("Tool models (*.json)"));
    if (path.isEmpty())
        return;
    try {
        setTool(io::readToolModel(path.toStdString()));
    } catch (const io::InputError& e) {
        QMessageBox::warning(this, tr("Apsida"), tr("Could not load: %1").arg(e.what()));
    }
}

void ToolModelEditor::save() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save the tool model"), QString(),
                                                      tr("Tool models (*.json)"));
    if (path.isEmpty())
        return;
    try {
        io::writeToolModel(path.toStdString(), tool());
    } catch (const std::exception& e) {
        QMessageBox::warning(this, tr("Apsida"), tr("Could not save: %1").arg(e.what()));
    }
}

}  // namespace apsida::app
