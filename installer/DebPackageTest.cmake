# installer.deb_installs_and_runs: cpack makes the .deb from the build tree's CPackConfig.cmake
# (the programs as built, nothing rebuilt), its file list holds the programs, the desktop entry,
# the icon and the sample, its control file names the library packages, and the programs run from
# the package unpacked with dpkg-deb -x (the libraries are the system's).
# -DBINARY_DIR= -DCPACK= -DVERSION= -DWITH_DESKTOP=ON|OFF
cmake_minimum_required(VERSION 3.25)

set(work ${BINARY_DIR}/installer-test)
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

run(${CPACK} -G DEB --config ${BINARY_DIR}/CPackConfig.cmake -B ${work})
file(GLOB debs ${work}/*.deb)
list(LENGTH debs count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "expected one .deb in ${work}, found: ${debs}")
endif()
set(deb ${debs})
message(STATUS "package: ${deb}")

# The control file.
run(dpkg-deb -f ${deb} Package Version Architecture Depends Section)
message(STATUS "control:\n${out}")
foreach(want "Package: apsida" "Version: ${VERSION}" "Section: science" "Depends: ")
  string(FIND "${out}" "${want}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the control file lacks '${want}'")
  endif()
endforeach()
# libproj25: loaded on demand, not linked (geodesy/ProjContext.cpp), so named by hand.
string(FIND "${out}" "libproj" at)
if(at EQUAL -1)
  message(FATAL_ERROR "Depends lacks PROJ's runtime package")
endif()
if(WITH_DESKTOP)
  foreach(lib libqt6widgets6 libvtk9.1)
    string(FIND "${out}" "${lib}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "Depends lacks ${lib}")
    endif()
  endforeach()
endif()

# The file list.
run(dpkg-deb -c ${deb})
set(listing "${out}")
set(wanted ./usr/bin/apsida-cli ./usr/lib/apsida/libapsida_cli.so ./usr/share/apsida/samples/sample-stations.las
    ./usr/share/apsida/samples/sample-stations.truth.csv
    ./usr/share/apsida/samples/sample-inout.las ./usr/share/apsida/samples/sample-inout.truth.csv)
if(WITH_DESKTOP)
  list(APPEND wanted ./usr/bin/apsida ./usr/share/applications/apsida.desktop
       ./usr/share/icons/hicolor/scalable/apps/apsida.svg ./usr/share/mime/packages/apsida.xml
       ./usr/share/apsida/translations/apsida_ru.qm)
endif()
foreach(path ${wanted})
  string(REGEX MATCH " ${path}\n" found "${listing}")
  if(NOT found)
    message(FATAL_ERROR "the package lacks ${path}; it holds:\n${listing}")
  endif()
endforeach()

# Unpacked, the programs run.
set(root ${work}/root)
run(dpkg-deb -x ${deb} ${root})
run(${root}/usr/bin/apsida-cli --version)
if(NOT out MATCHES "apsida-cli ${VERSION}")
  message(FATAL_ERROR "apsida-cli --version printed '${out}'")
endif()
message(STATUS "${out}")
# Anything but --version runs in the module the launcher loads from the package's ../lib/apsida
# (not the build tree's: the dynamic loader's trace names the file it maps).
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=files ${root}/usr/bin/apsida-cli --help
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE trace)
if(NOT rc EQUAL 0 OR NOT out MATCHES "process")
  message(FATAL_ERROR "apsida-cli --help failed (${rc}): '${out}'")
endif()
string(FIND "${trace}" "${root}/usr/bin/../lib/apsida/libapsida_cli.so" at)
if(at EQUAL -1)
  message(FATAL_ERROR "apsida-cli did not load the package's libapsida_cli.so:\n${trace}")
endif()
if(WITH_DESKTOP)
  set(ENV{QT_QPA_PLATFORM} offscreen)
  run(${root}/usr/bin/apsida --version)
  if(NOT out MATCHES "apsida ${VERSION}")
    message(FATAL_ERROR "apsida --version printed '${out}'")
  endif()
  message(STATUS "${out}")

  # The desktop entry: desktop-file-validate where installed, else the keys it must have.
  set(entry ${root}/usr/share/applications/apsida.desktop)
  find_program(VALIDATE desktop-file-validate)
  if(VALIDATE)
    run(${VALIDATE} ${entry})
    message(STATUS "desktop-file-validate: ok ${out}")
  else()
    message(STATUS "desktop-file-validate not installed (desktop-file-utils); checking the keys")
    file(STRINGS ${entry} lines)
    list(GET lines 0 first)
    if(NOT first STREQUAL "[Desktop Entry]")
      message(FATAL_ERROR "${entry} does not start with [Desktop Entry]")
    endif()
    foreach(key "Type=Application" "Name=Apsida" "Exec=apsida %f" "Icon=apsida"
            "Categories=Science;Geoscience;")
      list(FIND lines "${key}" at)
      if(at EQUAL -1)
        message(FATAL_ERROR "${entry} lacks ${key}")
      endif()
    endforeach()
  endif()
endif()
file(REMOVE_RECURSE ${work})
message(STATUS "the package installs and runs")
