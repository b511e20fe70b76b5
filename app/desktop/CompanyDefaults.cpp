#include "CompanyDefaults.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSettings>

#include "GridChooser.h"

namespace apsida::app {

CompanyDefaults CompanyDefaults::load() {
    QSettings s;
    CompanyDefaults d;
    d.doglegPer = s.value(QStringLiteral("defaults/doglegPer"), 10).toInt() == 30 ? 30 : 10;
    d.grid =
        s.value(QStringLiteral("defaults/grid"), QStringLiteral("utm")).toString().toStdString();
    d.language = s.value(QStringLiteral("defaults/language")).toString();
    return d;
}

void CompanyDefaults::save() const {
    QSettings s;
    s.setValue(QStringLiteral("defaults/doglegPer"), doglegPer);
    s.setValue(QStringLiteral("defaults/grid"), QString::fromStdString(grid));
    s.setValue(QStringLiteral("defaults/language"), language);
}

io::ProjectSettings CompanyDefaults::settings() const {
    io::ProjectSettings p;
    p.doglegPer = doglegPer;
    p.grid = grid;
    return p;
}

std::optional<double> CompanyDefaults::rememberedLatitude() {
    const QVariant v = QSettings().value(QStringLiteral("defaults/latitude"));
    bool ok = false;
    const double d = v.toDouble(&ok);
    return v.isValid() && ok ? std::optional<double>(d) : std::nullopt;
}

void CompanyDefaults::rememberLatitude(double degrees) {
    QSettings().setValue(QStringLiteral("defaults/latitude"), degrees);
}

CompanyDefaultsDialog::CompanyDefaultsDialog(const CompanyDefaults& d, QWidget* parent)
    : QDialog(parent) {
    setWindowTitle(tr("Company defaults"));
    auto* form = new QFormLayout(this);
    auto* note =
        new QLabel(tr("Every log opened without a project starts with these; a project "
                      "keeps its own settings."));
    note->setWordWrap(true);
    form->addRow(note);
    dogleg_ = new QComboBox;
    dogleg_->setObjectName(QStringLiteral("defaultDogleg"));
    dogleg_->addItem(tr("°/10 m"), 10);
    dogleg_->addItem(tr("°/30 m"), 30);
    dogleg_->setCurrentIndex(d.doglegPer == 30 ? 1 : 0);
    form->addRow(tr("Dogleg severity"), dogleg_);
    grid_ = new GridChooser;
    grid_->setObjectName(QStringLiteral("defaultGrid"));
    grid_->setGrid(d.grid);
    form->addRow(tr("Map grid"), grid_);
    language_ = new QComboBox;
    language_->setObjectName(QStringLiteral("defaultLanguage"));
    language_->addItem(tr("as the system"), QString());
    language_->addItem(QStringLiteral("English"), QStringLiteral("en"));
    language_->addItem(QStringLiteral("Русский"), QStringLiteral("ru"));
    language_->setCurrentIndex(std::max(0, language_->findData(d.language)));
    form->addRow(tr("Language (from the next start)"), language_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(grid_, &GridChooser::validityChanged, buttons->button(QDialogButtonBox::Ok),
            &QWidget::setEnabled);
    form->addRow(buttons);
}

CompanyDefaults CompanyDefaultsDialog::defaults() const {
    CompanyDefaults d;
    d.doglegPer = dogleg_->currentData().toInt();
    d.grid = grid_->grid();
    d.language = language_->currentData().toString();
    return d;
}

}  // namespace apsida::app
