#pragma once
// The passport's words in English and Russian (the trade's terms: shared/notes/glossary.md): the
// sections, the tables' columns, the accuracy statement's sentences, the processing parameters.

#include <QString>

namespace apsida::report {

/// The passport's words in one language.
struct PassportWords {
    QString title, wellData, field, pad, well, company, service, tool, serial, calibration,
        surveyDate, interval, crew, lat, lon, latitudeUsed, grid, wellheadGrid, convergence, ekb,
        ground, inclinometry, md, inc, azTrue, azGrid, tvd, stretch, absDepth, north, east, disp,
        dispAz, dls, qcTitle, station, status, positions, formula, why, sigmaAz, earthRate, flags,
        inOut, whipstock, heading, toolface, sigma, plots, plan, section, azError, rose, settings,
        version, ok, rejected, none, page, dInc, dAz, accepted, yes, no, metre, sigmaDAz,
        withinExpected;
    // The accuracy statement: title, table columns, the sources, the sentences (with %n).
    QString accuracy, accSource, accStation, accContinuous, accMajor, accMinor, accMajorAz,
        accHighSide, accLateral, accSigmaTvd, accTvd95, accModel, accConfidence, accAxes, accRows,
        accBottom, accNotStated, ellipses, ellipsesScaled, ellipsesToScale;
    // The warnings of the reader and the run (the QC section): title, columns, none.
    QString warnings, warnWhere, warnText, noWarnings, warnLine;
    // The rose's compass letters.
    QString roseN, roseE, roseS, roseW;
    // The plots' axes, the section's title, the rose in the GUI's two conventions.
    QString axisEast, axisNorth, axisAlong, axisTvd, axisMd, axisSigma, sectionAt, sectionFromTd,
        sectionFromProject, roseHeading, roseToolface, roseHS, roseR, roseLS, roseL;
};

/// The words of the processing parameters' table (where the trajectory starts is
/// text::Wording::tieSource's, the CLI's words).
struct ParameterWords {
    QString estimator, estimatorName[3], formula, formulaName[5], step, spans, spansClosed,
        spansOpen, grid, gridNone, latitude, fromLog, fromSettings, start, tieValues, doglegPer,
        log, logValue, software, processedAt, logChecksum, toolModel, toolGyro, toolOther;
};

/// "en" or "ru" (anything else: English).
PassportWords passportWords(const QString& lang);
ParameterWords parameterWords(const QString& lang);

}  // namespace apsida::report
