#pragma once
// Small helpers the 2D views share (free functions, no state): nice ticks, depth drawn downward
// (VTK 9.1 has no reversed axis, so depth is plotted as −depth and labelled positive), equal axis
// scales for plan and section, and table columns. VTK types are forward-declared only.

#include <vector>

class vtkAxis;
class vtkChartXY;
class vtkPlotArea;
class vtkTable;

namespace apsida::views::chart {

/// Round tick positions (1, 2, 5 × 10ⁿ steps) covering [lo, hi], about `count` of them.
std::vector<double> niceTicks(double lo, double hi, int count);

/// An axis that plots −depth: custom ticks at nice positions of its current range, labelled with
/// the positive depth. Call again after the range changes (the views do before each render).
void labelDownward(vtkAxis* axis, int count = 8);

/// Sets a chart's bottom and left axes (fixed) so that one unit is as long across as up, with the
/// box [xMin, xMax] × [yMin, yMax] inside the plot area of the last layout, plus a margin.
void equalScale(vtkChartXY* chart, double xMin, double xMax, double yMin, double yMax);

/// Appends a column of doubles named `name` to the table.
void addColumn(vtkTable* table, const char* name, const std::vector<double>& values);

/// A filled band lo…hi along x, without masked points (a break is a stretch of zero height), in
/// the colour given; its upper array is named `name` (its legend label).
vtkPlotArea* addArea(vtkChartXY* chart, const char* xName, const std::vector<double>& x,
                     const std::vector<double>& lo, const char* name, const std::vector<double>& hi,
                     const unsigned char (&rgba)[4]);

/// Gives an area of addArea new points (the same array names).
void setAreaData(vtkPlotArea* area, const char* xName, const std::vector<double>& x,
                 const std::vector<double>& lo, const char* name, const std::vector<double>& hi);

/// A filled band lo…hi along x, broken where `valid` is 0, in the colour given; its upper array
/// is named `name` (its legend label). The caller styles the returned plot further. The breaks
/// are drawn at zero height, not masked (VTK 9.1's vtkPlotArea draws each masked segment once
/// more after every move of an axis).
vtkPlotArea* addMaskedArea(vtkChartXY* chart, const char* xName, const std::vector<double>& x,
                           const std::vector<double>& lo, const char* name,
                           const std::vector<double>& hi, const std::vector<char>& valid,
                           const unsigned char (&rgba)[4]);

}  // namespace apsida::views::chart
