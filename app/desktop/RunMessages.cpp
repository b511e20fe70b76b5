#include "RunMessages.h"

#include <QCoreApplication>

#include "text/Wording.h"

namespace apsida::app {

namespace {

struct Words {
    Q_DECLARE_TR_FUNCTIONS(apsida::app::RunMessages)
};

}  // namespace

std::optional<std::size_t> sampleAtLine(const io::RawLogFile& log, std::size_t line) {
    const std::size_t n = log.log.samples.size();
    if (line == 0 || n == 0 || log.lineOf(n - 1) < line)
        return std::nullopt;
    std::size_t lo = 0, hi = n - 1;  // the first sample whose line is >= line
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (log.lineOf(mid) < line)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

std::vector<views::RunMessage> runMessages(const run::Run& run) {
    std::vector<views::RunMessage> out;
    const io::RawLogFile& log = *run.log;
    const auto& time = log.log.samples.time;
    for (const io::Warning& w : run.warnings) {
        views::RunMessage m;
        m.where = w.line > 0 ? Words::tr("line %1").arg(w.line) : Words::tr("log");
        if (w.time)
            m.time = w.time;
        else if (const auto sample = sampleAtLine(log, w.line); sample && *sample < time.size())
            m.time = time[*sample];
        m.text = text::Wording().warning(w);
        out.push_back(std::move(m));
    }
    const core::ProcessedRun& r = run.result;
    for (const core::Message& f : r.qc.flags)
        out.push_back({Words::tr("run"), std::nullopt, text::Wording().say(f)});
    const auto& stations = r.run.point.stations;
    for (std::size_t i = 0; i < stations.size(); ++i) {
        for (const core::Message& f : stations[i].flags)
            out.push_back({Words::tr("station %1").arg(i + 1), stations[i].segment.startTime,
                           text::Wording().say(f)});
        if (!stations[i].ok)
            out.push_back({Words::tr("station %1").arg(i + 1), stations[i].segment.startTime,
                           Words::tr("rejected: %1").arg(text::Wording().say(stations[i].reason))});
    }
    for (std::size_t k = 0; k < r.run.continuous.size(); ++k) {
        const core::ContinuousSpanReport& c = r.run.continuous[k];
        if (!c.solved)
            out.push_back({Words::tr("span %1").arg(k + 1), c.span.startTime,
                           Words::tr("not solved: %1").arg(text::Wording().say(c.reason))});
        if (c.result)
            for (const core::Message& f : c.result->flags)
                out.push_back(
                    {Words::tr("span %1").arg(k + 1), c.span.startTime, text::Wording().say(f)});
    }
    if (!r.uncertaintyNote.empty())
        out.push_back(
            {Words::tr("run"), std::nullopt,
             Words::tr("accuracy not stated: %1").arg(text::Wording().say(r.uncertaintyNote))});
    return out;
}

}  // namespace apsida::app
