// The station rules of shared/spec/raw-log.md "What counts as a station", one test per rule, on
// hand-built sample series: a probe at a fixed attitude whose frame dwells and turns as told.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "MessagePrint.h"
#include "core/base/Conventions.h"
#include "core/segmentation/Segmenter.h"

namespace apsida::core {
namespace {

constexpr double kDeg = units::kDegree;

/// Appends samples at 10 Hz: the frame moves linearly from its current angle to `frameDeg`
/// over the first `turn` seconds, then dwells; depth moves linearly to `depth`.
class LogBuilder {
  public:
    explicit LogBuilder(double inclinationDeg = 30.0, double housingDeg = 40.0)
        : inclination_(inclinationDeg * kDeg), housing_(housingDeg * kDeg) {}

    LogBuilder& dwell(double seconds, double frameDeg, double turn = 4.0) {
        return segment(seconds, frameDeg, depth_, turn);
    }
    LogBuilder& travel(double seconds, double toDepth) {
        return segment(seconds, frame_ / kDeg, toDepth, 0.0);
    }
    LogBuilder& turnHousing(double byDeg) {
        housing_ += byDeg * kDeg;
        return *this;
    }
    LogBuilder& segment(double seconds, double frameDeg, double toDepth, double turn) {
        const double f0 = frame_, f1 = frameDeg * kDeg, d0 = depth_;
        const double df = units::wrapPi(f1 - f0);
        const int n = static_cast<int>(std::lround(seconds * kRate));
        for (int k = 1; k <= n; ++k) {
            const double u = k / kRate;
            const double frac = turn > 0.0 ? std::min(1.0, u / turn) : 1.0;
            frame_ = units::wrapTwoPi(f0 + df * frac);
            depth_ = d0 + (toDepth - d0) * (u / seconds);
            push();
        }
        frame_ = units::wrapTwoPi(f1);
        depth_ = toDepth;
        return *this;
    }
    RawSamples samples() const { return s_; }
    RawSamples& raw() { return s_; }

  private:
    static constexpr double kRate = 10.0;
    void push() {
        const double psi = housing_ + frame_;
        const Eigen::Vector3d n =
            conventions::specificForceBody(conventions::bodyToEnu(0.3, inclination_, psi), 1.0);
        s_.time.push_back(time_);
        time_ += 1.0 / kRate;
        s_.depth.push_back(depth_);
        s_.gyroRate.push_back(0.0);
        s_.accelX.push_back(n.x());
        s_.accelY.push_back(n.y());
        s_.accelZ.push_back(n.z());
        s_.frameAngle.push_back(frame_);
    }
    RawSamples s_;
    double inclination_, housing_;
    double frame_ = 0.0, depth_ = 100.0, time_ = 0.0;
};

/// The classic five positions 90° apart, back to the first, 40 s each.
LogBuilder& fivePositions(LogBuilder& b, double startDeg = 10.0) {
    for (double step : {0.0, 90.0, 180.0, 270.0, 360.0})
        b.dwell(40.0, startDeg + step);
    return b;
}

Segmentation segment(const RawSamples& s, const SegmentationSettings& cfg = {}) {
    Result<Segmentation> r = segmentRawLog(s, cfg);
    EXPECT_TRUE(r.ok());
    return r.ok() ? r.value() : Segmentation{};
}

TEST(Segmenter, FivePositionsMakeOneStationWithSettlingCut) {
    LogBuilder b;
    fivePositions(b).travel(30.0, 150.0);
    const Segmentation seg = segment(b.samples());
    ASSERT_EQ(seg.stations.size(), 1U);
    const StationSegment& st = seg.stations[0];
    EXPECT_FALSE(st.rejected) << st.reason;
    ASSERT_EQ(st.positions.size(), 5U);
    EXPECT_NEAR(st.depth, 100.0, 1e-9);
    const RawSamples s = b.samples();
    for (std::size_t k = 0; k < 5; ++k) {
        const PositionSegment& p = st.positions[k];
        EXPECT_NEAR(units::wrapPi(p.frameAngle - (10.0 + 90.0 * static_cast<double>(k)) * kDeg),
                    0.0, 1e-9);
        EXPECT_NEAR(s.time[p.begin] - s.time[p.steadyBegin], 2.0, 0.11);  // settling cut
        EXPECT_GE(p.duration, 10.0);
    }
    EXPECT_EQ(seg.moving.size(), 1U);
    EXPECT_TRUE(seg.stops.empty());
}

TEST(Segmenter, TheDepartureIsCutFromTheLastPosition) {
    LogBuilder b;
    fivePositions(b).travel(30.0, 150.0);
    const RawSamples s = b.samples();
    const Segmentation seg = segment(s);
    ASSERT_EQ(seg.stations.size(), 1U);
    const auto& positions = seg.stations[0].positions;
    // The last position ends 2 s before the still range does; the others end at their turn.
    const std::size_t stillEnd = seg.moving.front().begin;
    EXPECT_NEAR(s.time[stillEnd - 1] - s.time[positions.back().end - 1], 2.0, 0.11);
    EXPECT_GT(positions[3].end - positions[3].begin, positions[4].end - positions[4].begin);
}

TEST(Segmenter, FrameAngleWrappingThroughZero) {
    LogBuilder b;
    fivePositions(b, 300.0).travel(20.0, 120.0);
    const Segmentation seg = segment(b.samples());
    ASSERT_EQ(seg.stations.size(), 1U);
    EXPECT_FALSE(seg.stations[0].rejected) << seg.stations[0].reason;
    EXPECT_EQ(seg.stations[0].positions.size(), 5U);
}

TEST(Segmenter, TwoStationsApartInDepth) {
    LogBuilder b;
    fivePositions(b).travel(60.0, 160.0);
    fivePositions(b, 45.0).travel(10.0, 170.0);
    const Segmentation seg = segment(b.samples());
    ASSERT_EQ(seg.stations.size(), 2U);
    EXPECT_NEAR(seg.stations[1].depth, 160.0, 1e-9);
    EXPECT_FALSE(seg.stations[1].rejected);
    EXPECT_EQ(seg.moving.size(), 2U);
}

TEST(Segmenter, FourPositionsWithoutReturnAreEnough) {
    LogBuilder b;
    for (double f : {0.0, 90.0, 180.0, 270.0})
        b.dwell(40.0, f);
    b.travel(20.0, 130.0);
    const Segmentation seg = segment(b.samples());
    ASSERT_EQ(seg.stations.size(), 1U);
    EXPECT_FALSE(seg.stations[0].rejected) << seg.stations[0].reason;
    EXPECT_EQ(seg.stations[0].positions.size(), 4U);
}

TEST(Segmenter, TooFewPositionsAreRejectedWithReason) {
    LogBuilder b;
    for (double f : {0.0, 90.0, 180.0})
        b.dwell(40.0, f);
    b.travel(20.0, 130.0);
    const Segmentation seg = segment(b.samples());
    ASSERT_EQ(seg.stations.size(), 1U);
    EXPECT_TRUE(seg.stations[0].rejected);
    EXPECT_EQ(seg.stations[0].reason, Message(MessageKind::TooFewPositions, {3.0, 4.0}));
}

TEST(Segmenter, ShortPositionIsRejectedWithReason) {
    LogBuilder b;
    b.dwell(40.0, 0.0).dwell(40.0, 90.0).dwell(10.0, 180.0).dwell(40.0, 270.0).dwell(40.0, 0.0);
    b.travel(20.0, 130.0);
    const Segmentation seg = segment(b.samples());
    ASSERT_EQ(seg.stations.size(), 1U);
    EXPECT_TRUE(seg.stations[0].rejected);
    EXPECT_EQ(seg.stations[0].reason.kind, MessageKind::PositionTooShort) << seg.stations[0].reason;
    EXPECT_EQ(seg.stations[0].reason.value(0), 3.0);  // the third position
    EXPECT_LT(seg.stations[0].reason.value(1), 10.0);
    EXPECT_EQ(seg.stations[0].reason.value(2), 10.0);
}

TEST(Segmenter, PositionsTooCloseAreRejected) {
    LogBuilder b;
    for (double f : {0.0, 20.0, 110.0, 200.0, 290.0, 0.0})
        b.dwell(40.0, f);
    b.travel(20.0, 130.0);
    const Segmentation seg = segment(b.samples());
    ASSERT_EQ(seg.stations.size(), 1U);
    EXPECT_TRUE(seg.stations[0].rejected);
    const Message& why = seg.stations[0].reason;
    ASSERT_EQ(why.kind, MessageKind::PositionsTooClose) << why;
    EXPECT_EQ(why.value(0), 1.0);
    EXPECT_EQ(why.value(1), 2.0);
    EXPECT_NEAR(why.value(2), 20.0, 0.05);
    EXPECT_NEAR(why.value(3), 30.0, 1e-9);
}

TEST(Segmenter, HousingTurningDuringTheStationIsRejected) {
    LogBuilder b;
    b.dwell(40.0, 0.0).dwell(40.0, 90.0);
    b.turnHousing(8.0);
    b.dwell(40.0, 180.0).dwell(40.0, 270.0).dwell(40.0, 0.0).travel(20.0, 130.0);
    const Segmentation seg = segment(b.samples());
    ASSERT_EQ(seg.stations.size(), 1U);
    EXPECT_TRUE(seg.stations[0].rejected);
    EXPECT_EQ(seg.stations[0].reason.kind, MessageKind::HousingTurned) << seg.stations[0].reason;
}

TEST(Segmenter, HousingTurnIsSeenNearVerticalToo) {
    LogBuilder b(1.5, 0.0);
    b.dwell(40.0, 0.0).dwell(40.0, 90.0);
    b.turnHousing(30.0);
    b.dwell(40.0, 180.0).dwell(40.0, 270.0).dwell(40.0, 0.0).travel(20.0, 130.0);
    const Segmentation seg = segment(b.samples());
    ASSERT_EQ(seg.stations.size(), 1U);
    EXPECT_TRUE(seg.stations[0].rejected) << "a 30 deg turn at 1.5 deg must be seen";
}

TEST(Segmenter, NullGyroInAPositionRejectsTheStation) {
    LogBuilder b;
    fivePositions(b).travel(20.0, 130.0);
    RawSamples s = b.samples();
    const Segmentation clean = segment(s);
    ASSERT_EQ(clean.stations.size(), 1U);
    const PositionSegment& p = clean.stations[0].positions[2];
    for (std::size_t i = p.begin; i < p.end; ++i)
        s.gyroRate[i] = std::numeric_limits<double>::quiet_NaN();
    const Segmentation seg = segment(s);
    ASSERT_EQ(seg.stations.size(), 1U);
    EXPECT_TRUE(seg.stations[0].rejected);
    const Message& why = seg.stations[0].reason;
    ASSERT_EQ(why.kind, MessageKind::TooFewUsableSamples) << why;
    EXPECT_EQ(why.value(0), 3.0);
    EXPECT_EQ(why.value(1), 0.0);
    EXPECT_GT(why.value(2), 0.0);
}

TEST(Segmenter, StandingWithoutTurningIsAStopNotAStation) {
    LogBuilder b;
    b.dwell(60.0, 0.0).travel(30.0, 130.0).dwell(30.0, 0.0).travel(10.0, 140.0);
    const Segmentation seg = segment(b.samples());
    EXPECT_TRUE(seg.stations.empty());
    EXPECT_EQ(seg.stops.size(), 2U);
    EXPECT_EQ(seg.moving.size(), 2U);
}

TEST(Segmenter, DepthMovingSplitsAStation) {
    LogBuilder b;
    b.dwell(40.0, 0.0).dwell(40.0, 90.0).dwell(40.0, 180.0);
    b.travel(3.0, 100.5);  // the cable slipped by half a metre
    b.dwell(40.0, 270.0).dwell(40.0, 0.0).travel(20.0, 130.0);
    const Segmentation seg = segment(b.samples());
    ASSERT_EQ(seg.stations.size(), 2U);
    EXPECT_TRUE(seg.stations[0].rejected);
    EXPECT_TRUE(seg.stations[1].rejected);
}

TEST(Segmenter, SettingsAreHonoured) {
    LogBuilder b;
    b.dwell(40.0, 0.0).dwell(40.0, 90.0).dwell(10.0, 180.0).dwell(40.0, 270.0).dwell(40.0, 0.0);
    b.travel(20.0, 130.0);
    SegmentationSettings cfg;
    cfg.minimumPositionDuration = 4.0;
    cfg.departureGuard = 1.0;
    const Segmentation seg = segment(b.samples(), cfg);
    ASSERT_EQ(seg.stations.size(), 1U);
    EXPECT_FALSE(seg.stations[0].rejected) << seg.stations[0].reason;

    cfg.settlingTime = 6.0;  // not below the shortest position
    EXPECT_FALSE(segmentRawLog(b.samples(), cfg).ok());
}

TEST(Segmenter, UnequalCurvesAreAnError) {
    LogBuilder b;
    fivePositions(b);
    RawSamples s = b.samples();
    s.frameAngle.pop_back();
    EXPECT_FALSE(segmentRawLog(s).ok());
}

}  // namespace
}  // namespace apsida::core
