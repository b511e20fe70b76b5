#pragma once
// The bytes of a file and the text of a PDF (pdftotext -layout), for the tests that compare what
// two front ends wrote.

#include <QProcess>
#include <QString>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace apsida::test {

/// The whole file as bytes ("" when it cannot be read).
inline std::string bytesOf(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The PDF's text as pdftotext -layout gives it ("" when pdftotext fails).
inline std::string pdfText(const std::filesystem::path& pdf) {
    QProcess p;
    p.start(QStringLiteral("pdftotext"),
            {QStringLiteral("-layout"), QString::fromStdString(pdf.string()), QStringLiteral("-")});
    if (!p.waitForFinished(60000) || p.exitCode() != 0)
        return {};
    return p.readAllStandardOutput().toStdString();
}

}  // namespace apsida::test
