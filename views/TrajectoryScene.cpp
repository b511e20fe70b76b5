#include "TrajectoryScene.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3D.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <QCoreApplication>
#include <QString>

#include <algorithm>
#include <cmath>
#include <string>

#include "ChartSupport.h"
#include "PlannedPath.h"
#include "SceneLabels.h"
#include "TextStyle.h"
#include "UncertaintyGeometry.h"
#include "WellPath.h"
#include "core/base/Units.h"
#include "core/processing/Processing.h"
#include "core/trajectory/MinimumCurvature.h"
#include "core/uncertainty/ErrorEllipse.h"

namespace apsida::views {

using core::TrajectoryPoint;

struct TrajectoryScene::Impl {
    vtkSmartPointer<vtkRenderer> renderer;
    std::vector<vtkSmartPointer<vtkProp>> props;
    std::vector<std::array<double, 3>> stations;
    std::vector<StationQc> states;
    std::array<double, 2> colourRange{0.0, 0.0};
    std::size_t ellipses = 0;
    double exaggeration = 1.0;
    SceneLabels labels;
    vtkSmartPointer<vtkActor> highlight;
    double highlightRadius = 1.0;
    std::array<double, 6> camera{};             // position, focal point as framed by build
    std::vector<std::array<double, 3>> points;  // the trajectory's, in world coordinates
    bool framed = false;
    std::vector<std::vector<std::array<double, 3>>> plannedRings;
    std::vector<std::array<double, 3>> plannedCentres;
    std::vector<double> plannedBars;

    void add(vtkProp* prop) {
        renderer->AddViewProp(prop);
        props.emplace_back(prop);
    }
};

namespace {

/// The scene's words, through Qt's translator (apsida_ru.ts, context
/// apsida::views::TrajectoryScene).
struct Words {
    Q_DECLARE_TR_FUNCTIONS(apsida::views::TrajectoryScene)
};

constexpr double kDarkText[3] = {0.15, 0.15, 0.2};

std::array<double, 3> worldOf(const TrajectoryPoint& p) {
    return {p.east, p.north, -p.verticalDepth};
}

/// The path on the arcs, every `step` of MD or closer, with the scalar the tube is coloured by.
vtkSmartPointer<vtkPolyData> pathOf(const core::ProcessedRun& run, ColourBy colourBy, int doglegPer,
                                    double step) {
    const auto& t = run.trajectory;
    const auto& survey = run.run.survey;
    const DensePath dense = densePath(t, step);
    vtkNew<vtkPoints> points;
    vtkNew<vtkDoubleArray> scalar;
    scalar->SetName("colour");
    const auto sigmaAt = [&](std::size_t i) {
        return i < survey.size() ? core::units::radToDeg(survey[i].azimuthSigma) : 0.0;
    };
    for (std::size_t k = 0; k < dense.points.size(); ++k) {
        const auto w = worldOf(dense.points[k]);
        points->InsertNextPoint(w.data());
        const std::size_t i = dense.segment[k];
        const double f = dense.fraction[k];
        if (colourBy == ColourBy::AzimuthSigma) {
            scalar->InsertNextValue(i == 0 ? sigmaAt(0)
                                           : (1 - f) * sigmaAt(i - 1) + f * sigmaAt(i));
        } else {
            // Dogleg severity per 10 (or 30) m: the interval's own (constant along its arc);
            // the first point takes the first interval's.
            const std::size_t j = std::min(std::max<std::size_t>(i, 1), t.size() - 1);
            scalar->InsertNextValue(
                core::units::radToDeg(t[j].doglegPer(static_cast<double>(doglegPer))));
        }
    }
    vtkNew<vtkCellArray> lines;
    const vtkIdType count = points->GetNumberOfPoints();
    lines->InsertNextCell(static_cast<int>(count));
    for (vtkIdType i = 0; i < count; ++i)
        lines->InsertCellPoint(i);
    auto path = vtkSmartPointer<vtkPolyData>::New();
    path->SetPoints(points);
    path->SetLines(lines);
    path->GetPointData()->SetScalars(scalar);
    return path;
}

vtkSmartPointer<vtkActor> actorOf(vtkAlgorithmOutput* port, double r, double g, double b) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(port);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(r, g, b);
    return actor;
}

/// The same for a built polydata, in one colour (its scalars, if any, not shown).
vtkSmartPointer<vtkActor> actorOf(vtkPolyData* data, double r, double g, double b) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data);
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(r, g, b);
    return actor;
}

/// The 95 % envelope: a ring normal to the hole at every dense point (the covariance linear in MD
/// between survey points), joined ring to ring by quads; and the rings of the ellipse points as
/// lines. Point j of neighbouring rings correspond (core::ellipseOutline).
struct Envelope {
    vtkSmartPointer<vtkPolyData> surface, rings;
    std::size_t ringCount = 0;
};

Envelope envelopeOf(const core::ProcessedRun& run, double step, double scale) {
    const auto& t = run.trajectory;
    const auto& cov = run.positionCovariance;
    const int m = kEllipseOutlinePoints;
    const DensePath dense = densePath(t, step);
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> quads;
    for (std::size_t k = 0; k < dense.points.size(); ++k) {
        for (const auto& p : perpendicularRing(dense.points[k], covarianceAt(cov, dense, k), scale))
            points->InsertNextPoint(p.data());
        if (k == 0)
            continue;
        const vtkIdType a = static_cast<vtkIdType>((k - 1) * m), b = static_cast<vtkIdType>(k * m);
        for (vtkIdType j = 0; j < m; ++j) {
            const vtkIdType next = (j + 1) % m;
            const vtkIdType quad[4] = {a + j, a + next, b + next, b + j};
            quads->InsertNextCell(4, quad);
        }
    }
    Envelope e;
    e.surface = vtkSmartPointer<vtkPolyData>::New();
    e.surface->SetPoints(points);
    e.surface->SetPolys(quads);

    vtkNew<vtkPoints> ringPoints;
    vtkNew<vtkCellArray> ringLines;
    for (std::size_t i : ellipsePoints(run.run.survey)) {
        const auto ring = perpendicularRing(t[i], cov[i], scale);
        ringLines->InsertNextCell(static_cast<int>(ring.size()) + 1);
        const vtkIdType first = ringPoints->GetNumberOfPoints();
        for (const auto& p : ring)
            ringLines->InsertCellPoint(ringPoints->InsertNextPoint(p.data()));
        ringLines->InsertCellPoint(first);
        ++e.ringCount;
    }
    e.rings = vtkSmartPointer<vtkPolyData>::New();
    e.rings->SetPoints(ringPoints);
    e.rings->SetLines(ringLines);
    return e;
}

/// The plan's colour (violet, as WellPlotScene's).
constexpr double kPlanned[3] = {0.55, 0.2, 0.75};

/// The planned path as dashes along the arcs: two pieces of a dense path drawn, one left out.
vtkSmartPointer<vtkPolyData> dashesOf(const std::vector<TrajectoryPoint>& t) {
    const double span = t.back().station.measuredDepth - t.front().station.measuredDepth;
    const DensePath dense = densePath(t, std::max(0.5, span / 150.0));
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    for (std::size_t k = 0; k < dense.points.size(); ++k) {
        const auto w = worldOf(dense.points[k]);
        const vtkIdType id = points->InsertNextPoint(w.data());
        if (k % 3 == 2) {
            const vtkIdType ids[3] = {id - 2, id - 1, id};
            lines->InsertNextCell(3, ids);
        }
    }
    auto out = vtkSmartPointer<vtkPolyData>::New();
    out->SetPoints(points);
    out->SetLines(lines);
    return out;
}

}  // namespace

TrajectoryScene::TrajectoryScene() : impl_(std::make_unique<Impl>()) {}
TrajectoryScene::~TrajectoryScene() {
    clear();
}

const std::vector<std::array<double, 3>>& TrajectoryScene::stationPositions() const {
    return impl_->stations;
}
std::array<double, 2> TrajectoryScene::colourRange() const {
    return impl_->colourRange;
}

std::size_t TrajectoryScene::ellipseCount() const {
    return impl_->ellipses;
}

double TrajectoryScene::ellipseExaggeration() const {
    return impl_->exaggeration;
}

const std::vector<std::vector<std::array<double, 3>>>& TrajectoryScene::plannedRings() const {
    return impl_->plannedRings;
}
const std::vector<std::array<double, 3>>& TrajectoryScene::plannedCentres() const {
    return impl_->plannedCentres;
}
const std::vector<double>& TrajectoryScene::plannedBars() const {
    return impl_->plannedBars;
}

const std::vector<StationQc>& TrajectoryScene::stationStates() const {
    return impl_->states;
}

StationQc TrajectoryScene::qcOf(const core::StationReport& station) {
    if (!station.ok)
        return StationQc::Rejected;
    return station.flags.empty() ? StationQc::Ok : StationQc::Flagged;
}

std::array<double, 3> TrajectoryScene::colourOf(StationQc state) {
    switch (state) {
        case StationQc::Ok:
            return {0.10, 0.70, 0.20};
        case StationQc::Flagged:
            return {1.00, 0.55, 0.00};
        case StationQc::Rejected:
            break;
    }
    return {0.90, 0.10, 0.10};
}

void TrajectoryScene::clear() {
    Impl& d = *impl_;
    if (d.renderer)
        for (auto& prop : d.props)
            d.renderer->RemoveViewProp(prop);
    d.props.clear();
    d.labels.clear();
    d.highlight = nullptr;
    d.points.clear();
    d.stations.clear();
    d.states.clear();
    d.ellipses = 0;
    d.exaggeration = 1.0;
    d.framed = false;
    d.plannedRings.clear();
    d.plannedCentres.clear();
    d.plannedBars.clear();
}

void TrajectoryScene::build(vtkRenderer* renderer, const core::ProcessedRun& run,
                            const TrajectorySceneSettings& settings) {
    build(renderer, &run, nullptr, settings);
}

void TrajectoryScene::build(vtkRenderer* renderer, const core::ProcessedRun* runOrNull,
                            const PlannedPath* plan, const TrajectorySceneSettings& settings) {
    clear();
    Impl& d = *impl_;
    d.renderer = renderer;
    if (runOrNull && runOrNull->trajectory.empty())
        runOrNull = nullptr;
    if (plan && plan->trajectory.empty())
        plan = nullptr;
    if (!runOrNull && !plan)
        return;
    // Without a run the plan's path sets the labels and the frame.
    static const core::ProcessedRun kNoRun;
    const core::ProcessedRun& run = runOrNull ? *runOrNull : kNoRun;
    const auto& t = runOrNull ? run.trajectory : plan->trajectory;
    d.framed = true;

    // The scene's size sets the sizes of tube, glyphs and markers (a 50 m well and a 5 km one).
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};  // the wellhead is in the box
    for (const auto* path : {&t, plan ? &plan->trajectory : &t})
        for (const auto& p : *path) {
            const auto w = worldOf(p);
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], w[static_cast<std::size_t>(k)]);
                hi[k] = std::max(hi[k], w[static_cast<std::size_t>(k)]);
            }
        }
    const double extent = std::max(50.0, std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]));
    const double mdTop = t.front().station.measuredDepth, mdBottom = t.back().station.measuredDepth;
    const bool runEllipses =
        settings.ellipses && runOrNull && t.size() > 1 && run.positionCovariance.size() == t.size();
    const bool planEllipses = settings.ellipses && plan && !plan->points.empty();
    if (runEllipses || planEllipses)
        d.exaggeration = sharedExaggeration(runOrNull, planEllipses ? plan : nullptr);

    // The plan: dashes along its path, horizontal rings and TVD bars at its predicted points.
    if (plan) {
        const vtkSmartPointer<vtkActor> dashes =
            actorOf(dashesOf(plan->trajectory), kPlanned[0], kPlanned[1], kPlanned[2]);
        dashes->GetProperty()->SetLineWidth(3.0f);
        d.add(dashes);
    }
    if (planEllipses) {
        const double k = core::kEllipseScale95 * d.exaggeration;
        vtkNew<vtkPoints> ringPoints;
        vtkNew<vtkCellArray> ringLines, barLines;
        for (std::size_t i = 0; i < plan->points.size(); ++i) {
            const TrajectoryPoint& p = plan->points[i];
            const double z = -p.verticalDepth;
            std::vector<std::array<double, 3>> ring;
            for (const auto& q : planOutline(p, plan->covariance[i], k))
                ring.push_back({q[0], q[1], z});
            ringLines->InsertNextCell(static_cast<int>(ring.size()) + 1);
            const vtkIdType first = ringPoints->GetNumberOfPoints();
            for (const auto& q : ring)
                ringLines->InsertCellPoint(ringPoints->InsertNextPoint(q.data()));
            ringLines->InsertCellPoint(first);
            const double half = core::kNormalScale95 *
                                std::sqrt(std::max(0.0, plan->covariance[i](2, 2))) *
                                d.exaggeration;
            const vtkIdType bar[2] = {ringPoints->InsertNextPoint(p.east, p.north, z + half),
                                      ringPoints->InsertNextPoint(p.east, p.north, z - half)};
            barLines->InsertNextCell(2, bar);
            d.plannedRings.push_back(std::move(ring));
            d.plannedCentres.push_back(worldOf(p));
            d.plannedBars.push_back(half);
        }
        for (vtkCellArray* cells : {ringLines.Get(), barLines.Get()}) {
            vtkNew<vtkPolyData> lines;
            lines->SetPoints(ringPoints);
            lines->SetLines(cells);
            const vtkSmartPointer<vtkActor> actor =
                actorOf(lines, kPlanned[0], kPlanned[1], kPlanned[2]);
            actor->GetProperty()->SetLineWidth(cells == barLines.Get() ? 4.0f : 2.0f);
            d.add(actor);
        }
    }
    if (plan) {
        const QString caption =
            !planEllipses ? Words::tr("planned path (dashed)")
            : d.exaggeration > 1.0
                ? Words::tr("planned (dashed), predicted 95 % x%1").arg(d.exaggeration, 0, 'f', 0)
                : Words::tr("planned (dashed), predicted 95 %");
        d.add(d.labels.addFixed({0.02, runEllipses ? 0.075 : 0.03}, caption, 13,
                                {kPlanned[0], kPlanned[1], kPlanned[2]}));
    }

    // The tube, coloured through a blue-to-red table, with its scalar bar.
    vtkSmartPointer<vtkPolyData> path = runOrNull
                                            ? pathOf(run, settings.colourBy, settings.doglegPer,
                                                     std::max(1.0, (mdBottom - mdTop) / 400.0))
                                            : vtkSmartPointer<vtkPolyData>::New();
    double range[2] = {0.0, 1.0};
    if (runOrNull)
        path->GetPointData()->GetScalars()->GetRange(range);
    if (range[1] - range[0] < 1e-6)
        range[1] = range[0] + 1.0;
    impl_->colourRange = {range[0], range[1]};
    vtkNew<vtkLookupTable> lut;
    lut->SetHueRange(0.667, 0.0);
    lut->SetTableRange(range);
    lut->Build();
    if (runOrNull && t.size() > 1) {
        vtkNew<vtkTubeFilter> tube;
        tube->SetInputData(path);
        tube->SetRadius(0.004 * extent);
        tube->SetNumberOfSides(16);
        tube->CappingOn();
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputConnection(tube->GetOutputPort());
        mapper->SetLookupTable(lut);
        mapper->SetScalarRange(range);
        mapper->ScalarVisibilityOn();
        vtkNew<vtkActor> actor;
        actor->SetMapper(mapper);
        d.add(actor);
        vtkNew<vtkScalarBarActor> bar;
        bar->SetLookupTable(lut);
        const QString title = settings.colourBy == ColourBy::AzimuthSigma
                                  ? Words::tr("Azimuth σ, deg")
                              : settings.doglegPer == 30 ? Words::tr("DLS, deg/30 m")
                                                         : Words::tr("DLS, deg/10 m");
        // The title is a label of ours above the bar (the bar's own spills over its frame).
        bar->SetTitle("");
        bar->SetNumberOfLabels(5);
        bar->SetWidth(0.08);
        bar->SetHeight(0.45);
        bar->SetPosition(0.86, 0.05);
        d.labels.addObstacle({0.86, 0.05, 0.94, 0.50}, Words::tr("colour scale"));
        d.add(
            d.labels.addFixed({0.80, 0.52}, title, 13, {kDarkText[0], kDarkText[1], kDarkText[2]}));
        bar->GetTitleTextProperty()->SetColor(kDarkText[0], kDarkText[1], kDarkText[2]);
        bar->GetLabelTextProperty()->SetColor(kDarkText[0], kDarkText[1], kDarkText[2]);
        bar->UnconstrainedFontSizeOn();
        bar->GetTitleTextProperty()->SetFontSize(14);
        bar->GetLabelTextProperty()->SetFontSize(12);
        text::useFont(bar->GetTitleTextProperty());
        text::useFont(bar->GetLabelTextProperty());
        text::useFont(bar->GetAnnotationTextProperty());
        d.add(bar);
    }

    // The 95 % uncertainty: a translucent envelope and its rings at the ellipse points.
    if (runEllipses) {
        const Envelope envelope = envelopeOf(run, std::max(1.0, (mdBottom - mdTop) / 200.0),
                                             core::kEllipseScale95 * d.exaggeration);
        const vtkSmartPointer<vtkActor> surface = actorOf(envelope.surface, 0.95, 0.6, 0.2);
        surface->GetProperty()->SetOpacity(0.25);
        surface->GetProperty()->BackfaceCullingOff();
        d.add(surface);
        const vtkSmartPointer<vtkActor> rings = actorOf(envelope.rings, 0.85, 0.4, 0.05);
        rings->GetProperty()->SetLineWidth(2.0f);
        d.add(rings);
        d.ellipses = envelope.ringCount;
        const QString caption =
            d.exaggeration > 1.0 ? Words::tr("95 % uncertainty x%1").arg(d.exaggeration, 0, 'f', 0)
                                 : Words::tr("95 % uncertainty");
        d.add(d.labels.addFixed({0.02, 0.03}, caption, 13, {0.75, 0.35, 0.05}));
    }

    // Stations: spheres in their QC colour, at their MD on the trajectory.
    vtkNew<vtkPoints> stationPoints;
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    colours->SetName("qc");
    for (const auto& station : run.run.point.stations) {
        const auto at = worldOf(trajectoryAt(t, station.segment.depth));
        const StationQc state = qcOf(station);
        d.stations.push_back(at);
        d.states.push_back(state);
        stationPoints->InsertNextPoint(at.data());
        const auto rgb = colourOf(state);
        colours->InsertNextTuple3(255 * rgb[0], 255 * rgb[1], 255 * rgb[2]);
    }
    if (!d.stations.empty()) {
        vtkNew<vtkPolyData> cloud;
        cloud->SetPoints(stationPoints);
        cloud->GetPointData()->SetScalars(colours);
        vtkNew<vtkSphereSource> sphere;
        sphere->SetRadius(0.012 * extent);
        sphere->SetThetaResolution(20);
        sphere->SetPhiResolution(20);
        vtkNew<vtkGlyph3D> glyphs;
        glyphs->SetInputData(cloud);
        glyphs->SetSourceConnection(sphere->GetOutputPort());
        glyphs->ScalingOff();
        glyphs->SetColorModeToColorByScalar();
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputConnection(glyphs->GetOutputPort());
        mapper->SetColorModeToDirectScalars();
        mapper->SetScalarModeToUsePointData();
        vtkNew<vtkActor> actor;
        actor->SetMapper(mapper);
        d.add(actor);
    }

    // The wellhead: a flat grey block at the origin.
    vtkNew<vtkCubeSource> head;
    head->SetXLength(0.04 * extent);
    head->SetYLength(0.04 * extent);
    head->SetZLength(0.01 * extent);
    d.add(actorOf(head->GetOutputPort(), 0.35, 0.35, 0.4));
    d.add(
        d.labels.add({0, 0, 0.01 * extent}, Words::tr("wellhead"), 13, SceneLabels::Name, {10, 0}));

    // North arrow beyond the grid's south-east corner, lying on the ground (z = 0), clear of the
    // wellhead.
    const double arrowLength = 0.15 * extent;
    vtkNew<vtkArrowSource> arrow;
    vtkNew<vtkTransform> turn;
    turn->Translate(hi[0] + 0.15 * extent, lo[1] - 0.1 * extent, 0.0);
    turn->RotateZ(90.0);  // the arrow source points along +x; north is +y
    turn->Scale(arrowLength, arrowLength, arrowLength);
    vtkNew<vtkTransformPolyDataFilter> placed;
    placed->SetInputConnection(arrow->GetOutputPort());
    placed->SetTransform(turn);
    d.add(actorOf(placed->GetOutputPort(), 0.75, 0.1, 0.1));
    d.add(d.labels.add({hi[0] + 0.15 * extent, lo[1] - 0.1 * extent + 1.1 * arrowLength, 0.0},
                       Words::tr("N"), 18, SceneLabels::Name, {0, 0}, {0.75, 0.1, 0.1}));

    // MD labels every interval, beside the path.
    std::vector<double> marks;
    if (settings.depthLabelInterval > 0.0) {
        for (double md =
                 std::ceil(mdTop / settings.depthLabelInterval) * settings.depthLabelInterval;
             md <= mdBottom; md += settings.depthLabelInterval)
            marks.push_back(md);
    } else {
        marks = chart::niceTicks(mdTop, mdBottom, 10);
    }
    for (double md : marks) {
        d.add(d.labels.add(worldOf(trajectoryAt(t, md)), Words::tr("%1 m").arg(md, 0, 'f', 0), 12,
                           SceneLabels::Mark, {10, 0}));
    }

    // Axes of our own (vtkCubeAxesActor's labels cannot be kept apart): a grid on the bottom
    // plane, east along its south edge, north along its east edge, TVD down its south-west
    // corner; every number a label that gives way to the titles and marks (SceneLabels).
    const double pad = 0.05 * extent;
    const double x0 = lo[0] - pad, x1 = hi[0] + pad, y0 = lo[1] - pad, y1 = hi[1] + pad;
    const std::vector<double> depthTicks = chart::niceTicks(0.0, pad - lo[2], 5);
    const double zBottom = depthTicks.empty() ? lo[2] - pad : -depthTicks.back();
    const double zb = std::min(zBottom, lo[2] - 0.5 * pad);
    vtkNew<vtkPoints> gridPoints;
    vtkNew<vtkCellArray> gridLines, axisLines;
    const auto segment = [&](vtkCellArray* cells, std::array<double, 3> a,
                             std::array<double, 3> b) {
        const vtkIdType ids[2] = {gridPoints->InsertNextPoint(a.data()),
                                  gridPoints->InsertNextPoint(b.data())};
        cells->InsertNextCell(2, ids);
    };
    const std::array<double, 3> darkText{kDarkText[0], kDarkText[1], kDarkText[2]};
    for (double x : chart::niceTicks(x0, x1, 5)) {
        segment(gridLines, {x, y0, zb}, {x, y1, zb});
        d.add(d.labels.add({x, y0, zb}, QString::number(x, 'f', 0), 11, SceneLabels::Number,
                           {0, -12}, darkText));
    }
    for (double y : chart::niceTicks(y0, y1, 5)) {
        segment(gridLines, {x0, y, zb}, {x1, y, zb});
        d.add(d.labels.add({x1, y, zb}, QString::number(y, 'f', 0), 11, SceneLabels::Number, {8, 0},
                           darkText));
    }
    for (std::size_t k = 0; k < depthTicks.size(); ++k) {
        const double z = -depthTicks[k];
        if (z < zb)
            break;
        segment(axisLines, {x0, y0, z}, {x0 + 0.02 * extent, y0, z});
        const bool deepest = k + 1 == depthTicks.size() || -depthTicks[k + 1] < zb;
        d.add(d.labels.add({x0, y0, z},
                           deepest ? Words::tr("%1 m TVD").arg(depthTicks[k], 0, 'f', 0)
                                   : QString::number(depthTicks[k], 'f', 0),
                           11, deepest ? SceneLabels::Name : SceneLabels::Number, {-8, 0},
                           darkText));
    }
    segment(axisLines, {x0, y0, zb}, {x1, y0, zb});
    segment(axisLines, {x1, y0, zb}, {x1, y1, zb});
    segment(axisLines, {x0, y0, zb}, {x0, y0, 0.0});
    d.add(d.labels.add({0.5 * (x0 + x1), y0, zb}, Words::tr("East, m"), 13, SceneLabels::Title,
                       {0, -30}, darkText));
    d.add(d.labels.add({x1, 0.5 * (y0 + y1), zb}, Words::tr("North, m"), 13, SceneLabels::Title,
                       {45, -16}, darkText));
    for (auto [cells, rgb] : {std::pair<vtkCellArray*, double>{gridLines, 0.82},
                              std::pair<vtkCellArray*, double>{axisLines, 0.42}}) {
        vtkNew<vtkPolyData> lines;
        lines->SetPoints(gridPoints);
        lines->SetLines(cells);
        const vtkSmartPointer<vtkActor> actor = actorOf(lines, rgb, rgb, rgb + 0.04);
        actor->GetProperty()->SetLineWidth(1.0f);
        d.add(actor);
    }

    // The selection's marker (TrajectoryView::setHighlight moves it), hidden until asked for.
    vtkNew<vtkSphereSource> marker;
    d.highlightRadius = 0.025 * extent;
    marker->SetRadius(d.highlightRadius);
    marker->SetThetaResolution(24);
    marker->SetPhiResolution(24);
    d.highlight = actorOf(marker->GetOutputPort(), 1.0, 0.85, 0.1);
    d.highlight->GetProperty()->SetOpacity(0.55);
    d.highlight->VisibilityOff();
    d.add(d.highlight);
    if (runOrNull)
        for (const auto& p : t)
            d.points.push_back(worldOf(p));

    // Looking from the south-east and above, z up.
    vtkCamera* camera = renderer->GetActiveCamera();
    const double centre[3] = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0] + 0.8 * extent, centre[1] - 1.6 * extent,
                        centre[2] + 0.9 * extent);
    camera->SetViewUp(0.0, 0.0, 1.0);
    renderer->ResetCamera();
    renderer->ResetCameraClippingRange();
    double position[3], focal[3];
    camera->GetPosition(position);
    camera->GetFocalPoint(focal);
    d.camera = {position[0], position[1], position[2], focal[0], focal[1], focal[2]};
}

void TrajectoryScene::resetCamera() {
    Impl& d = *impl_;
    if (!d.renderer || !d.framed)
        return;
    vtkCamera* camera = d.renderer->GetActiveCamera();
    camera->SetPosition(d.camera[0], d.camera[1], d.camera[2]);
    camera->SetFocalPoint(d.camera[3], d.camera[4], d.camera[5]);
    camera->SetViewUp(0.0, 0.0, 1.0);
    d.renderer->ResetCamera();
    d.renderer->ResetCameraClippingRange();
}

void TrajectoryScene::setHighlight(const std::optional<std::array<double, 3>>& world) {
    Impl& d = *impl_;
    if (!d.highlight)
        return;
    d.highlight->SetVisibility(world ? 1 : 0);
    if (world)
        d.highlight->SetPosition((*world)[0], (*world)[1], (*world)[2]);
}

bool TrajectoryScene::highlightShown() const {
    return impl_->highlight && impl_->highlight->GetVisibility() != 0;
}

void TrajectoryScene::declutter(vtkRenderer* renderer) {
    impl_->labels.declutter(renderer);
}

std::vector<TextBox> TrajectoryScene::textBoxes(vtkRenderer* renderer, double pixelRatio) const {
    return impl_->labels.boxes(renderer, pixelRatio);
}

const std::vector<std::array<double, 3>>& TrajectoryScene::pointPositions() const {
    return impl_->points;
}

}  // namespace apsida::views
