#include "ViewTestSupport.h"

#include <QDir>
#include <map>
#include <stdexcept>

#include "core/simulation/SimulationScenarios.h"

namespace apsida::views::test {

const SampleRun& sampleRun(const std::string& scenario, double rate) {
    static std::map<std::pair<std::string, double>, SampleRun> cache;
    const auto key = std::make_pair(scenario, rate);
    auto it = cache.find(key);
    if (it != cache.end())
        return it->second;
    core::ScenarioSettings settings = core::scenarioSettings(scenario).value();
    settings.sampleRate = rate;
    SampleRun run;
    run.simulation = core::makeScenario(scenario, settings).value().simulate().value();
    auto processed = core::processLog(run.simulation.log, {});
    if (!processed)
        throw std::runtime_error("processLog failed: " + processed.error());
    run.processed = std::move(processed).value();
    return cache.emplace(key, std::move(run)).first->second;
}

int countPixels(const QImage& image, const std::function<bool(QRgb)>& predicate) {
    const QImage rgb = image.convertToFormat(QImage::Format_RGB32);
    int count = 0;
    for (int y = 0; y < rgb.height(); ++y)
        for (int x = 0; x < rgb.width(); ++x)
            count += predicate(rgb.pixel(x, y)) ? 1 : 0;
    return count;
}

std::string savePng(const QImage& image, const std::string& name) {
    const QString dir = QStringLiteral(APSIDA_VIEW_IMAGES_DIR);
    QDir().mkpath(dir);
    const QString path = dir + "/" + QString::fromStdString(name) + ".png";
    image.save(path);
    return path.toStdString();
}

}  // namespace apsida::views::test
