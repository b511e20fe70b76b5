#pragma once
// The passport's page of plots, drawn with QPainter as vector graphics: plan (with the 95 %
// horizontal ellipses), vertical section, azimuth σ against depth, the housing-heading rose.

#include <QPainter>
#include <QRectF>

#include "AccuracyStatement.h"
#include "PassportReport.h"
#include "PassportWords.h"

namespace apsida::report {

/// The plots on `page` (device pixels; u: device pixels per point).
void drawPassportPlots(QPainter& p, const QRectF& page, const PassportInput& in,
                       const PassportWords& w, const AccuracyStatement& acc, double u);

}  // namespace apsida::report
