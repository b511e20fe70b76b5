// The passport's ticks: round steps (1, 2, 5 × 10^k) covering the data, the decimals the step
// needs (σ of 0.42–0.71° reads 0.40 … 0.75, never "0 … 1"), no "-0", an empty range widened.

#include <gtest/gtest.h>

#include <QRectF>

#include "report/PlotAxes.h"

namespace apsida::report {
namespace {

TEST(PlotAxes, SigmaOfAFewTenthsOfADegreeHasDecimals) {
    const Ticks t = niceTicks(0.42, 0.71);
    EXPECT_DOUBLE_EQ(t.step, 0.05);
    EXPECT_EQ(t.decimals, 2);
    ASSERT_EQ(t.values.size(), 8U);
    EXPECT_EQ(tickLabel(t.values.front(), t.decimals), QStringLiteral("0.40"));
    EXPECT_EQ(tickLabel(t.values.back(), t.decimals), QStringLiteral("0.75"));
}

TEST(PlotAxes, DepthsGetRoundHundreds) {
    const Ticks t = niceTicks(50.0, 2600.0);
    EXPECT_DOUBLE_EQ(t.step, 500.0);
    EXPECT_EQ(t.decimals, 0);
    EXPECT_DOUBLE_EQ(t.values.front(), 0.0);
    EXPECT_DOUBLE_EQ(t.values.back(), 3000.0);
}

TEST(PlotAxes, NegativeValuesAndNoMinusZero) {
    const Ticks t = niceTicks(-13.0, 7.0);
    EXPECT_DOUBLE_EQ(t.step, 5.0);
    EXPECT_DOUBLE_EQ(t.values.front(), -15.0);
    EXPECT_EQ(tickLabel(-1e-12, 2), QStringLiteral("0.00"));
}

TEST(PlotAxes, AnEmptyRangeIsWidened) {
    const Ticks t = niceTicks(0.5, 0.5);
    ASSERT_GE(t.values.size(), 2U);
    EXPECT_LT(t.values.front(), 0.5);
    EXPECT_GT(t.values.back(), 0.5);
}

TEST(PlotAxes, EqualScalesTickTheStretchedAxisWithTheSameStep) {
    const Axes a = fitAxes(QRectF(0, 0, 400, 100), {{0, 0}, {100, 100}}, true, false);
    EXPECT_DOUBLE_EQ(a.x.step, a.y.step);
    EXPECT_GT(a.x.values.back(), 300.0);  // four times as wide: the x axis shows 0 … 400
    EXPECT_DOUBLE_EQ(a.y.values.back(), 100.0);
}

TEST(PlotAxes, ScaleBarIsRound) {
    EXPECT_DOUBLE_EQ(scaleBarLength(3500.0), 500.0);
    EXPECT_DOUBLE_EQ(scaleBarLength(120.0), 20.0);
}

}  // namespace
}  // namespace apsida::report
