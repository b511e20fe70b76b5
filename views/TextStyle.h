#pragma once
// One font for every text VTK draws in the views. VTK's embedded fonts (Arial, Courier, Times)
// hold no Cyrillic and no Greek, so the Russian words and σ, τ would come out as boxes: the views
// use DejaVu Sans (Debian's fonts-dejavu-core) from its file instead, regular or bold as the text
// asks. Where the file is missing they fall back to VTK's Arial and say so once on stderr. VTK
// types are forward-declared only.

#include <string>

class vtkChart;
class vtkTextProperty;

namespace apsida::views::text {

/// The regular (or bold) DejaVu Sans file, looked up once; empty when it is not installed.
const std::string& fontFile(bool bold = false);

/// Sets the property's font to the file of fontFile(its bold flag), or to Arial without one. Call
/// after setting the bold flag.
void useFont(vtkTextProperty* property);

/// The same for a chart's title, the titles and labels of its four axes and its legend.
void useFont(vtkChart* chart);

}  // namespace apsida::views::text
