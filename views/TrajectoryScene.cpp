#include "TrajectoryScene.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeAxesActor.h>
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
#include <vtkStringArray.h>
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

vtkSmartPointer<vtkBillboardTextActor3D> labelAt(const std::array<double, 3>& at,
                                                 const QString& words, int size) {
    auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    label->SetInput(words.toUtf8().constData());
    label->SetPosition(at[0], at[1], at[2]);
    label->SetDisplayOffset(10, 0);
    label->GetTextProperty()->SetFontSize(size);
    label->GetTextProperty()->SetColor(kDarkText[0], kDarkText[1], kDarkText[2]);
    label->GetTextProperty()->SetVerticalJustificationToCentered();
    text::useFont(label->GetTextProperty());
    return label;
}

/// The major tick step vtkCubeAxesActor 9.1 takes for an axis of length `range` > 0
/// (AdjustTicksComputeRange: the power of ten below it, halved under 5 ticks, fifths under 3).
double cubeAxesStep(double range) {
    double power = std::log10(range);
    power = power < 0.0 ? std::floor(power) : std::floor(power + 1e-9);
    const double decade = std::pow(10.0, power);
    const int ticks = static_cast<int>(std::floor(range / decade + 1e-9)) + 1;
    return decade / (ticks <= 2 ? 5.0 : ticks < 5 ? 2.0 : 1.0);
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
    d.stations.clear();
    d.states.clear();
    d.ellipses = 0;
    d.exaggeration = 1.0;
}

void TrajectoryScene::build(vtkRenderer* renderer, const core::ProcessedRun& run,
                            const TrajectorySceneSettings& settings) {
    clear();
    Impl& d = *impl_;
    d.renderer = renderer;
    const auto& t = run.trajectory;
    if (t.empty())
        return;

    // The scene's size sets the sizes of tube, glyphs and markers (a 50 m well and a 5 km one).
    double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};  // the wellhead is in the box
    for (const auto& p : t) {
        const auto w = worldOf(p);
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], w[static_cast<std::size_t>(k)]);
            hi[k] = std::max(hi[k], w[static_cast<std::size_t>(k)]);
        }
    }
    const double extent = std::max(50.0, std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]));
    const double mdTop = t.front().station.measuredDepth, mdBottom = t.back().station.measuredDepth;

    // The tube, coloured through a blue-to-red table, with its scalar bar.
    vtkSmartPointer<vtkPolyData> path = pathOf(run, settings.colourBy, settings.doglegPer,
                                               std::max(1.0, (mdBottom - mdTop) / 400.0));
    double range[2];
    path->GetPointData()->GetScalars()->GetRange(range);
    if (range[1] - range[0] < 1e-6)
        range[1] = range[0] + 1.0;
    impl_->colourRange = {range[0], range[1]};
    vtkNew<vtkLookupTable> lut;
    lut->SetHueRange(0.667, 0.0);
    lut->SetTableRange(range);
    lut->Build();
    if (t.size() > 1) {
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
        bar->SetTitle(title.toUtf8().constData());
        bar->SetNumberOfLabels(5);
        bar->SetWidth(0.08);
        bar->SetHeight(0.45);
        bar->SetPosition(0.83, 0.05);  // room for the title, centred over the bar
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
    if (settings.ellipses && t.size() > 1 && run.positionCovariance.size() == t.size()) {
        d.exaggeration = runExaggeration(run);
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
        vtkNew<vtkTextActor> legend;
        legend->SetInput(caption.toUtf8().constData());
        legend->GetTextProperty()->SetFontSize(13);
        legend->GetTextProperty()->SetColor(0.75, 0.35, 0.05);
        text::useFont(legend->GetTextProperty());
        legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
        legend->GetPositionCoordinate()->SetValue(0.02, 0.03);
        d.add(legend);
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
    d.add(labelAt({0, 0, 0.01 * extent}, Words::tr("wellhead"), 13));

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
    d.add(labelAt({hi[0] + 0.15 * extent, lo[1] - 0.1 * extent + 1.1 * arrowLength, 0.0},
                  Words::tr("N"), 18));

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
        d.add(labelAt(worldOf(trajectoryAt(t, md)), Words::tr("%1 m").arg(md, 0, 'f', 0), 12));
    }

    // Axes with a grid.
    vtkNew<vtkCubeAxesActor> axes;
    const double pad = 0.05 * extent;
    // The vertical axis from 0 down to a whole number of its steps, labelled by our own strings
    // (VTK spreads them evenly from end to end): TVD positive downward, the deepest with its unit
    // in place of the axis title. VTK 9.1 cannot label a reversed range (one stray label in 2D
    // mode), and its 2D title of a vertical axis lies over the labels.
    const double step = cubeAxesStep(std::max(pad - lo[2], 1.0));
    const double steps = std::ceil((pad - lo[2]) / step - 1e-9);
    vtkNew<vtkStringArray> depthLabels;
    depthLabels->InsertNextValue(
        Words::tr("%1 m TVD").arg(steps * step, 0, 'f', 0).toStdString());  // the deepest
    for (double k = steps - 1.0; k >= 0.0; k -= 1.0)
        depthLabels->InsertNextValue(QString::number(k * step, 'f', 0).toStdString());
    axes->SetBounds(lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad, -steps * step, 0.0);
    axes->SetZAxisRange(-steps * step, 0.0);
    axes->SetAxisLabels(2, depthLabels);
    axes->SetCamera(renderer->GetActiveCamera());
    axes->SetXTitle(Words::tr("East, m").toUtf8().constData());
    axes->SetYTitle(Words::tr("North, m").toUtf8().constData());
    axes->SetZTitle("");
    axes->SetXLabelFormat("%.0f");
    axes->SetYLabelFormat("%.0f");
    axes->SetZLabelFormat("%.0f");
    axes->SetLabelScaling(false, 0, 0, 0);  // metres as they are, no ×10³
    axes->SetFlyModeToOuterEdges();
    axes->SetScreenSize(7.0);  // smaller labels: at 640 px wide they ran into each other
    axes->SetLabelOffset(12.0);
    axes->SetUse2DMode(1);  // FreeType with the views' font; vtkVectorText is ASCII only
    axes->DrawXGridlinesOn();
    axes->DrawYGridlinesOn();
    axes->SetGridLineLocation(vtkCubeAxesActor::VTK_GRID_LINES_FURTHEST);
    for (int k = 0; k < 3; ++k) {
        axes->GetTitleTextProperty(k)->SetColor(kDarkText[0], kDarkText[1], kDarkText[2]);
        axes->GetLabelTextProperty(k)->SetColor(kDarkText[0], kDarkText[1], kDarkText[2]);
        axes->GetTitleTextProperty(k)->SetFontSize(13);
        axes->GetLabelTextProperty(k)->SetFontSize(11);
        text::useFont(axes->GetTitleTextProperty(k));
        text::useFont(axes->GetLabelTextProperty(k));
    }
    axes->GetXAxesLinesProperty()->SetColor(0.4, 0.4, 0.45);
    axes->GetYAxesLinesProperty()->SetColor(0.4, 0.4, 0.45);
    axes->GetZAxesLinesProperty()->SetColor(0.4, 0.4, 0.45);
    axes->GetXAxesGridlinesProperty()->SetColor(0.8, 0.8, 0.85);
    axes->GetYAxesGridlinesProperty()->SetColor(0.8, 0.8, 0.85);
    d.add(axes);

    // Looking from the south-east and above, z up.
    vtkCamera* camera = renderer->GetActiveCamera();
    const double centre[3] = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0] + 0.8 * extent, centre[1] - 1.6 * extent,
                        centre[2] + 0.9 * extent);
    camera->SetViewUp(0.0, 0.0, 1.0);
    renderer->ResetCamera();
    renderer->ResetCameraClippingRange();
}

}  // namespace apsida::views
