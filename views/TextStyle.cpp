#include "TextStyle.h"

#include <vtkAxis.h>
#include <vtkChart.h>
#include <vtkChartLegend.h>
#include <vtkTextProperty.h>

#include <cstdio>
#include <filesystem>

namespace apsida::views::text {

namespace {

constexpr const char* kDirectory = "/usr/share/fonts/truetype/dejavu/";

std::string find(const char* name) {
    const std::string path = std::string(kDirectory) + name;
    std::error_code ignored;
    return std::filesystem::is_regular_file(path, ignored) ? path : std::string();
}

}  // namespace

const std::string& fontFile(bool bold) {
    static const std::string regular = [] {
        std::string path = find("DejaVuSans.ttf");
        if (path.empty())
            std::fprintf(stderr,
                         "apsida: %sDejaVuSans.ttf not found (package fonts-dejavu-core); the "
                         "views' text falls back to VTK's Arial, without Cyrillic or Greek\n",
                         kDirectory);
        return path;
    }();
    static const std::string boldFace = [] {
        std::string path = find("DejaVuSans-Bold.ttf");
        return path.empty() ? regular : path;
    }();
    return bold ? boldFace : regular;
}

void useFont(vtkTextProperty* property) {
    if (!property)
        return;
    const std::string& file = fontFile(property->GetBold() != 0);
    if (file.empty()) {
        property->SetFontFamilyToArial();
        return;
    }
    property->SetFontFamily(VTK_FONT_FILE);
    property->SetFontFile(file.c_str());
}

void useFont(vtkChart* chart) {
    if (!chart)
        return;
    useFont(chart->GetTitleProperties());
    for (int a : {vtkAxis::LEFT, vtkAxis::BOTTOM, vtkAxis::RIGHT, vtkAxis::TOP}) {
        if (vtkAxis* axis = chart->GetAxis(a)) {
            useFont(axis->GetTitleProperties());
            useFont(axis->GetLabelProperties());
        }
    }
    if (vtkChartLegend* legend = chart->GetLegend())
        useFont(legend->GetLabelProperties());
}

}  // namespace apsida::views::text
