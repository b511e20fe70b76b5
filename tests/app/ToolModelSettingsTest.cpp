// The tool model in the desktop (issue 13): the settings dialog shows every magnitude of the data
// sheet and gives back what it was given when nothing is edited; an edit reaches the settings;
// a tool model set on the window reprocesses the run, its depth scale factor widens the TVD
// interval at TD and the run's description names it (the passport and result.json state it).

#include <gtest/gtest.h>

#include <QDir>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <cmath>

#include "AppTestSupport.h"
#include "SettingsDialog.h"
#include "ToolModelEditor.h"
#include "io/ToolModelFile.h"

namespace apsida::app {
namespace {

using test::Opened;
using test::waitProcessed;

core::ToolModel someTool() {
    core::ToolModel t = core::defaultToolModel();
    t.name = "gyro-b 17";
    t.gyro.instabilitySigma = core::units::degphToRadps(0.07);
    t.frame.indexingSigma = 0.2 * core::units::kDegree;
    t.depth.scaleFactorSigma = 8e-4;
    return t;
}

TEST(ToolModelSettings, DialogGivesBackWhatItWasGiven) {
    io::ProjectSettings s;
    s.tool = someTool();
    SettingsDialog dialog(s);
    const core::ToolModel back = dialog.settings().tool;
    EXPECT_EQ(back.name, "gyro-b 17");
    const auto a = io::toolModelEntries(s.tool);
    const auto b = io::toolModelEntries(back);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_NEAR(b[i].value, a[i].value, 1e-9 * std::max(1.0, std::abs(a[i].value)))
            << a[i].section << "/" << a[i].key;
    // For a look at it (docs, review): the dialog as the user sees it.
    dialog.resize(640, 720);
    dialog.show();
    QTest::qWait(50);
    QDir().mkpath(QStringLiteral(APSIDA_VIEW_IMAGES_DIR));
    EXPECT_TRUE(
        dialog.grab().save(QStringLiteral(APSIDA_VIEW_IMAGES_DIR "/settings-tool-model.png")));
    // Every magnitude has a label of its own (none shown as its JSON key).
    for (const io::ToolModelEntry& e : a)
        EXPECT_NE(ToolModelEditor::labelOf(e.section, e.key).toStdString(),
                  e.section + "/" + e.key);
}

TEST(ToolModelSettings, AnEditReachesTheSettings) {
    io::ProjectSettings s;
    SettingsDialog dialog(s);
    auto* spin = dialog.findChild<QDoubleSpinBox*>(QStringLiteral("depth/scale_factor_ppm"));
    ASSERT_NE(spin, nullptr);
    spin->setValue(1000.0);
    auto* name = dialog.findChild<ToolModelEditor*>()->findChild<QLineEdit*>();
    ASSERT_NE(name, nullptr);
    name->setText(QStringLiteral("gyro-c"));
    const core::ToolModel t = dialog.settings().tool;
    EXPECT_DOUBLE_EQ(t.depth.scaleFactorSigma, 1e-3);
    EXPECT_EQ(t.name, "gyro-c");
    EXPECT_DOUBLE_EQ(t.gyro.misalignmentYSigma, core::defaultToolModel().gyro.misalignmentYSigma);
    // A correlation time of zero is not offered (the budget would divide by it).
    auto* tau = dialog.findChild<QDoubleSpinBox*>(QStringLiteral("gyro/instability_tau_s"));
    ASSERT_NE(tau, nullptr);
    tau->setValue(0.0);
    EXPECT_GT(dialog.settings().tool.gyro.instabilityTime, 0.0);
}

TEST(ToolModelSettings, TheWindowReprocessesWithTheToolModel) {
    Opened o;
    const double before = o.window.document().processed().result.accuracy.back().vertical95;
    io::ProjectSettings s = o.window.document().settings();
    s.tool = someTool();
    s.tool.depth.scaleFactorSigma = 2e-3;  // four times the data sheet's
    o.window.setSettings(s, QStringLiteral("Tool model"));
    ASSERT_TRUE(waitProcessed(o.window));
    const run::Run& r = o.window.document().processed();
    EXPECT_EQ(r.description.tool.name, "gyro-b 17");
    const double after = r.result.accuracy.back().vertical95;
    // The TVD interval is mostly the depth scale factor over ~1,180 m of TVD.
    EXPECT_GT(after, 3.0 * before) << before << " m -> " << after << " m";
}

}  // namespace
}  // namespace apsida::app
