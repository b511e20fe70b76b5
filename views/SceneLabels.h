#pragma once
// The 3D view's text: labels anchored at world points (the axes' numbers and titles, the MD marks,
// the wellhead, north) drawn flat on the screen, each with a priority, and screen rectangles that
// text must keep off (the colour scale). Before every frame `declutter` shows a label only where
// it overlaps no label of higher priority and no obstacle, so the labels never collide at any
// size, zoom or turn of the camera; `boxes` says where the shown ones are. VTK types are
// forward-declared; the actors live in the .cpp.

#include <QString>
#include <array>
#include <memory>
#include <vector>

#include "TextBox.h"

class vtkProp;
class vtkRenderer;

namespace apsida::views {

class SceneLabels {
  public:
    /// Higher first: titles, then the named marks, then the numbers.
    enum Priority { Number = 0, Mark = 1, Name = 2, Title = 3, Fixed = 4 };

    SceneLabels();
    ~SceneLabels();
    SceneLabels(const SceneLabels&) = delete;
    SceneLabels& operator=(const SceneLabels&) = delete;

    /// A label at `world`, `offset` display pixels beside it (x right, y up), left-aligned when
    /// offset.x > 0, centred otherwise; returns its actor for the caller to add to the renderer.
    vtkProp* add(const std::array<double, 3>& world, const QString& text, int fontSize,
                 Priority priority, std::array<int, 2> offset = {0, 0},
                 std::array<double, 3> rgb = {0.15, 0.15, 0.2});
    /// A caption at a fixed place of the viewport (normalized, its lower left corner), always shown
    /// and kept clear by the other labels.
    vtkProp* addFixed(const std::array<double, 2>& normalized, const QString& text, int fontSize,
                      std::array<double, 3> rgb);
    /// A rectangle in normalized viewport coordinates (x0, y0, x1, y1) no label may enter.
    void addObstacle(const std::array<double, 4>& normalized, const QString& name);
    void clear();

    /// Shows the labels that fit, highest priority first (ties: in the order added).
    void declutter(vtkRenderer* renderer);
    /// The shown labels' boxes and the obstacles, in widget pixels (y down) for a widget of the
    /// renderer's height in device pixels divided by `pixelRatio`.
    [[nodiscard]] std::vector<TextBox> boxes(vtkRenderer* renderer, double pixelRatio) const;
    [[nodiscard]] std::size_t shownCount() const;
    [[nodiscard]] std::size_t count() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace apsida::views
