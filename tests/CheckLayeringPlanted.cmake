# Checks that CheckLayering.cmake fails where it should: it copies the layers' sources into WORK,
# runs the check on the clean copy (it must pass), then plants one violation at a time (an upward
# include, a VTK header in a views header, a core part including a part it does not name, …) and
# passes only when the check fails with exactly the expected FILE:LINE messages, and no others.
#
# Run as: cmake -DROOT=<source dir> -DWORK=<scratch dir> [-DQT_INCLUDE_DIR=<Qt 6 include root>]
#               -P CheckLayeringPlanted.cmake
cmake_policy(VERSION 3.25)
if(NOT ROOT OR NOT WORK)
  message(FATAL_ERROR "CheckLayeringPlanted.cmake: pass -DROOT=<source dir> -DWORK=<scratch dir>")
endif()
set(check "${CMAKE_CURRENT_LIST_DIR}/CheckLayering.cmake")
set(tree "${WORK}/tree")
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${tree}")
foreach(layer core geodesy io text report views run app)
  if(IS_DIRECTORY "${ROOT}/${layer}")
    file(COPY "${ROOT}/${layer}" DESTINATION "${tree}")
  endif()
endforeach()

set(failures "")
set(planted "")   # files written by the current case, removed after it
set(modified "")  # files of the copy the current case changed, restored after it

# plant(<path in the tree> <line>...): writes the file, one argument a line.
function(plant path)
  string(REPLACE ";" "\n" text "${ARGN}")
  if(EXISTS "${tree}/${path}")
    set(modified ${modified} ${path} PARENT_SCOPE)
  else()
    set(planted ${planted} ${path} PARENT_SCOPE)
  endif()
  file(WRITE "${tree}/${path}" "${text}\n")
endfunction()

# expect(<case> [<message>...]): runs the check on the tree; with no message it must pass, else it
# must fail and print exactly these findings (each message follows "${tree}/").
function(expect name)
  execute_process(COMMAND "${CMAKE_COMMAND}" "-DROOT=${tree}" "-DQT_INCLUDE_DIR=${QT_INCLUDE_DIR}"
                          -P "${check}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  set(problems "")
  if(NOT ARGN AND NOT rc EQUAL 0)
    list(APPEND problems "the check failed on a tree that keeps the layering")
  elseif(ARGN AND rc EQUAL 0)
    list(APPEND problems "the check passed")
  endif()
  string(REPLACE ";" "," flat "${out}")
  string(REPLACE "[" "(" flat "${flat}")
  string(REPLACE "]" ")" flat "${flat}")
  string(REPLACE "\n" ";" lines "${flat}")
  set(found "")
  foreach(line ${lines})
    if(line MATCHES "^${tree}/")
      string(LENGTH "${tree}/" cut)
      string(SUBSTRING "${line}" ${cut} -1 line)
      list(APPEND found "${line}")
    endif()
  endforeach()
  foreach(want ${ARGN})
    string(REPLACE ";" "," want "${want}")
    if(NOT want IN_LIST found)
      list(APPEND problems "missing: ${want}")
    endif()
  endforeach()
  foreach(got ${found})
    set(expected FALSE)
    foreach(want ${ARGN})
      if(got STREQUAL want)
        set(expected TRUE)
      endif()
    endforeach()
    if(NOT expected)
      list(APPEND problems "unexpected: ${got}")
    endif()
  endforeach()
  if(problems)
    string(REPLACE ";" "\n    " problems "${problems}")
    set(failures ${failures} "${name}:\n    ${problems}\n  the check's output:\n${out}" PARENT_SCOPE)
    message(STATUS "planted: ${name}: FAILED")
  else()
    message(STATUS "planted: ${name}: ok")
  endif()
endfunction()

# Undoes the current case's changes.
macro(clean)
  foreach(path ${planted})
    file(REMOVE "${tree}/${path}")
  endforeach()
  foreach(path ${modified})
    file(COPY_FILE "${ROOT}/${path}" "${tree}/${path}")
  endforeach()
  if(EXISTS "${tree}/run" AND NOT EXISTS "${ROOT}/run")
    file(REMOVE_RECURSE "${tree}/run")
  endif()
  if(EXISTS "${tree}/core/newpart")
    file(REMOVE_RECURSE "${tree}/core/newpart")
  endif()
  set(planted "")
  set(modified "")
endmacro()

set(dash "—")
expect("the clean tree")

plant(core/base/PlantedUpward.h "#pragma once" "" "#include \"views/VtkView.h\"")
expect("core includes views"
       "core/base/PlantedUpward.h:3: #include \"views/VtkView.h\" ${dash} core may not include views")
clean()

plant(views/PlantedScene.h "#pragma once" "#include <QWidget>" "#include <vtkActor.h>")
expect("a views header includes VTK"
       "views/PlantedScene.h:3: #include <vtkActor.h> ${dash} views/*.h may not include VTK (VTK only in views/*.cpp: headers forward-declare)")
clean()

plant(core/simulation/PlantedProgramme.cpp "#include \"core/simulation/ProbeSimulator.h\""
      "#include \"core/sensor/AllanDeviation.h\"" "#include \"core/station/StationSolver.h\"")
expect("core/simulation includes core/station"
       "core/simulation/PlantedProgramme.cpp:3: #include \"core/station/StationSolver.h\" ${dash} core/simulation may not include core/station")
clean()

plant(core/simulation/PlantedRelative.cpp "#include \"WellProfile.h\"" "#include \"../station/RateSolver.h\"")
expect("core/simulation includes core/station by a relative path"
       "core/simulation/PlantedRelative.cpp:2: #include \"../station/RateSolver.h\" ${dash} core/simulation may not include core/station")
clean()

# The parts' dependencies are read from core/CMakeLists.txt: naming station there allows it.
file(READ "${tree}/core/CMakeLists.txt" core_cmake)
string(REGEX REPLACE "(apsida_core_part\\(simulation[^)]*)\\)" "\\1 station)" changed "${core_cmake}")
if(changed STREQUAL core_cmake)
  list(APPEND failures "no apsida_core_part(simulation ...) call in core/CMakeLists.txt to extend")
endif()
file(WRITE "${tree}/core/CMakeLists.txt" "${changed}")
list(APPEND modified core/CMakeLists.txt)
plant(core/simulation/PlantedProgramme.cpp "#include \"core/station/StationSolver.h\"")
expect("core/simulation includes core/station once core/CMakeLists.txt names it")
clean()

plant(core/newpart/Planted.h "#pragma once" "#include \"core/base/Units.h\"")
expect("a folder of core that is no part"
       "core/newpart/Planted.h:1: core/newpart is no part of core: add apsida_core_part(newpart ...) to core/CMakeLists.txt")
clean()

plant(io/PlantedExport.cpp "#include \"io/CsvTable.h\"" "#include \"report/PassportReport.h\"")
plant(geodesy/PlantedGrid.cpp "#include \"io/CsvTable.h\"")
plant(views/PlantedPassport.cpp "#include \"report/PassportReport.h\"" "#include \"app/desktop/MainWindow.h\"")
plant(report/PlantedView.cpp "#include \"views/RunView.h\"" "#include \"geodesy/GridSystem.h\"")
expect("lower layers include higher ones and siblings"
       "io/PlantedExport.cpp:2: #include \"report/PassportReport.h\" ${dash} io may not include report"
       "geodesy/PlantedGrid.cpp:1: #include \"io/CsvTable.h\" ${dash} geodesy may not include io"
       "views/PlantedPassport.cpp:1: #include \"report/PassportReport.h\" ${dash} views may not include report"
       "views/PlantedPassport.cpp:2: #include \"app/desktop/MainWindow.h\" ${dash} views may not include app"
       "report/PlantedView.cpp:1: #include \"views/RunView.h\" ${dash} report may not include views"
       "report/PlantedView.cpp:2: #include \"geodesy/GridSystem.h\" ${dash} report may not include geodesy")
clean()

# run/ (a layer that may not exist yet): the passport's interface and Qt Core, nothing more.
plant(run/PlantedRun.cpp "#include \"report/PassportReport.h\"" "#include \"geodesy/GridProjection.h\""
      "#include \"io/ProjectFile.h\"" "#include \"core/processing/Processing.h\"" "#include <QString>"
      "#include <QtCore/QObject>")
plant(app/PlantedFrontEnd.cpp "#include \"run/PlantedRun.h\"" "#include \"views/RunView.h\"")
plant(views/PlantedScene.cpp "#include <vtkActor.h>" "#include <QWidget>")
expect("run includes the passport's interface, app includes run, views/*.cpp VTK")
clean()

plant(run/PlantedRun.cpp "#include \"report/AccuracyStatement.h\"" "#include <QPainter>"
      "#include <QWidget>" "#include <vtkActor.h>" "#include \"views/RunView.h\"" "#include \"app/Version.h\"")
expect("run includes more than it may"
       "run/PlantedRun.cpp:1: #include \"report/AccuracyStatement.h\" ${dash} run may not include report (only report/PassportReport.h, report/PlanReport.h)"
       "run/PlantedRun.cpp:2: #include <QPainter> ${dash} run may not include QtGui (run: Qt Core only)"
       "run/PlantedRun.cpp:3: #include <QWidget> ${dash} run may not include QtWidgets (run: Qt Core only)"
       "run/PlantedRun.cpp:4: #include <vtkActor.h> ${dash} run may not include VTK"
       "run/PlantedRun.cpp:5: #include \"views/RunView.h\" ${dash} run may not include views"
       "run/PlantedRun.cpp:6: #include \"app/Version.h\" ${dash} run may not include app")
clean()

plant(core/base/PlantedLibraries.h "#pragma once" "#include <cmath>" "#include <Eigen/Core>"
      "#include <GeographicLib/Geocentric.hpp>" "#include <QString>" "#include <vtkActor.h>"
      "#include <proj.h>" "#include <nlohmann/json.hpp>" "#include <pugixml.hpp>"
      "#include <fast_float/fast_float.h>" "#include <unistd.h>")
set(why "(core: the standard library, Eigen and GeographicLib only)")
expect("core includes third-party libraries"
       "core/base/PlantedLibraries.h:5: #include <QString> ${dash} core may not include QtCore ${why}"
       "core/base/PlantedLibraries.h:6: #include <vtkActor.h> ${dash} core may not include VTK ${why}"
       "core/base/PlantedLibraries.h:7: #include <proj.h> ${dash} core may not include PROJ ${why}"
       "core/base/PlantedLibraries.h:8: #include <nlohmann/json.hpp> ${dash} core may not include nlohmann_json ${why}"
       "core/base/PlantedLibraries.h:9: #include <pugixml.hpp> ${dash} core may not include pugixml ${why}"
       "core/base/PlantedLibraries.h:10: #include <fast_float/fast_float.h> ${dash} core may not include fast_float ${why}"
       "core/base/PlantedLibraries.h:11: #include <unistd.h> ${dash} core may not include <unistd.h> ${why}")
clean()

plant(core/base/PlantedFiles.cpp "#include <cstdio>" "#include <fstream>" "#include <filesystem>"
      "int n = std::snprintf(buffer, sizeof buffer, \"%d\", 1)  // snprintf: allowed"
      "std::FILE* file = std::fopen(\"x\", \"r\")" "// std::puts in a comment is no call"
      "std::printf(\"%d\", n)")
set(why "core opens no files and prints nothing (<cstdio> for snprintf only)")
expect("core opens files"
       "core/base/PlantedFiles.cpp:2: #include <fstream> ${dash} core may not include <fstream> (core opens no files)"
       "core/base/PlantedFiles.cpp:3: #include <filesystem> ${dash} core may not include <filesystem> (core opens no files)"
       "core/base/PlantedFiles.cpp:5: std::FILE* file = std::fopen(\"x\", \"r\") ${dash} ${why}"
       "core/base/PlantedFiles.cpp:7: std::printf(\"%d\", n) ${dash} ${why}")
clean()

plant(geodesy/PlantedGrid.h "#pragma once" "#include <proj.h>" "#include <QString>" "#include <vtkActor.h>")
plant(io/PlantedText.h "#pragma once" "#include <QString>" "#include <vtkActor.h>" "#include <pugixml.hpp>")
set(why "(proj.h only in geodesy/ProjContext.h, so that no header hands PROJ's C API on)")
expect("geodesy and io include Qt, VTK, PROJ"
       "geodesy/PlantedGrid.h:2: #include <proj.h> ${dash} geodesy may not include PROJ ${why}"
       "geodesy/PlantedGrid.h:3: #include <QString> ${dash} geodesy may not include QtCore"
       "geodesy/PlantedGrid.h:4: #include <vtkActor.h> ${dash} geodesy may not include VTK"
       "io/PlantedText.h:2: #include <QString> ${dash} io may not include QtCore"
       "io/PlantedText.h:3: #include <vtkActor.h> ${dash} io may not include VTK")
clean()

plant(report/PlantedTable.cpp "#include <QPainter>" "#include <QString>" "#include <QTableView>"
      "#include <QtWidgets/QWidget>" "#include <vtkRenderer.h>")
set(why "(report: Qt Core and Gui only, no widgets)")
expect("report includes widgets and VTK"
       "report/PlantedTable.cpp:3: #include <QTableView> ${dash} report may not include QtWidgets ${why}"
       "report/PlantedTable.cpp:4: #include <QtWidgets/QWidget> ${dash} report may not include QtWidgets ${why}"
       "report/PlantedTable.cpp:5: #include <vtkRenderer.h> ${dash} report may not include VTK")
clean()

# Length: 800 lines pass, 801 do not.
string(REPEAT "// a line\n" 800 lines800)
file(WRITE "${tree}/views/PlantedLong.cpp" "${lines800}")
list(APPEND planted views/PlantedLong.cpp)
expect("a file of 800 lines")
file(APPEND "${tree}/views/PlantedLong.cpp" "// one line more\n")
expect("a file of 801 lines"
       "views/PlantedLong.cpp: 801 lines ${dash} a source file has at most 800: split it")
clean()

# The allow-list of long files: an entry may not grow, and goes once its file is short again.
file(STRINGS "${check}" allowed REGEX "^set\\(long_files_allowed")
string(REGEX MATCHALL "[^ \"]+:[0-9]+" allowed "${allowed}")
foreach(entry ${allowed})
  string(REGEX REPLACE ":[0-9]+$" "" path "${entry}")
  string(REGEX REPLACE "^.*:" "" cap "${entry}")
  math(EXPR over "${cap} + 1")
  string(REPEAT "// a line\n" ${over} text)
  plant(${path} "${text}")
  # plant() adds a newline: over + 1 lines.
  math(EXPR over "${over} + 1")
  expect("${path} grows beyond its allowance"
         "${path}: ${over} lines ${dash} over 800 and over the ${cap} it is allowed for now: split it")
  plant(${path} "// short now")
  expect("${path} is short again"
         "${path}: 1 lines ${dash} under 800 now: remove it from long_files_allowed in tests/CheckLayering.cmake")
  clean()
endforeach()

if(failures)
  string(REPLACE ";" "\n" text "${failures}")
  message(FATAL_ERROR "the layering check did not fail as it should:\n${text}")
endif()
message(STATUS "planted: the layering check fails on every planted violation")
