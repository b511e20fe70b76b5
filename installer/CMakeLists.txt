# Packaging: one Debian package, made by CPack (`cmake --build BUILD --target package`, or
# `cpack -G DEB --config BUILD/CPackConfig.cmake`), with apsida-cli and, with the views, the
# desktop app, its desktop entry, icon, project-file MIME type and translations; the sample logs
# for both. Installed under /usr: the desktop app finds its sample at
# <bindir>/../share/apsida/samples/sample-stations.las.

# The sample raw logs with their truth (the point survey; the in-run / out-run pair), and the
# paper's bench table (the `bench` command's sample).
install(FILES ${PROJECT_SOURCE_DIR}/resources/samples/sample-stations.las
              ${PROJECT_SOURCE_DIR}/resources/samples/sample-stations.truth.csv
              ${PROJECT_SOURCE_DIR}/resources/samples/sample-inout.las
              ${PROJECT_SOURCE_DIR}/resources/samples/sample-inout.truth.csv
              ${PROJECT_SOURCE_DIR}/resources/samples/paper-bench-table.csv
        DESTINATION share/apsida/samples)
# The tool model of the data sheet, every key listed: a start for a tool class's own file.
install(FILES ${PROJECT_SOURCE_DIR}/resources/tools/datasheet-1ax.json
        DESTINATION share/apsida/tools)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION share/doc/apsida)

if(APSIDA_BUILD_VIEWS)
  install(FILES apsida.desktop DESTINATION share/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/apsida.svg
          DESTINATION share/icons/hicolor/scalable/apps)
  install(FILES apsida-mime.xml DESTINATION share/mime/packages RENAME apsida.xml)
  # The app loads its translations from its resources (:/i18n); the .qm files that
  # qt_add_translations built beside app/desktop are installed too, for other tools and for
  # translators to check what shipped.
  install(FILES ${PROJECT_BINARY_DIR}/app/desktop/apsida_ru.qm
                ${PROJECT_BINARY_DIR}/app/desktop/apsida_en.qm
          DESTINATION share/apsida/translations)
endif()

set(CPACK_PACKAGE_NAME apsida)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "Apsida")
set(CPACK_PACKAGE_CONTACT "Apsida developers <apsida@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION
    "Apsida processes the raw logs of one-axis gyroscopic inclinometers: multi-position "
    "gyrocompassing stations and continuous runs, minimum-curvature trajectory, in-run / "
    "out-run comparison and QC, with exports to CSV, LAS 2.0, WITSML 1.4.1.1 and JSON. "
    "apsida-cli processes from the command line; apsida is the desktop application.")
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_STRIP_FILES ON)
# fonts-dejavu-core: the views draw their text (Cyrillic, σ, τ) in DejaVu Sans (views/TextStyle).
# qt6-translations-l10n: Qt's own words (the dialogs' buttons) in Russian (qtbase_ru.qm).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "hicolor-icon-theme, fonts-dejavu-core, qt6-translations-l10n")
# The library packages from the binaries (dpkg-shlibdeps, in dpkg-dev); without it, the runtime
# packages of what the build links on Debian 12.
# PROJ is loaded on demand (dlopen, geodesy/ProjContext.cpp), so dpkg-shlibdeps cannot see it:
# its runtime package is named here (libproj25 for libproj.so.25), CPack adds what it finds.
string(REGEX REPLACE "^lib([a-z]+)\\.so\\.([0-9]+)$" "lib\\1\\2" apsida_proj_package
       "${APSIDA_PROJ_SONAME}")
find_program(APSIDA_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(APSIDA_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${apsida_proj_package}")
else()
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)
  set(apsida_depends "libc6, libstdc++6, libgcc-s1, libgeographiclib23, ${apsida_proj_package}")
  if(APSIDA_BUILD_VIEWS)
    string(APPEND apsida_depends ", libqt6core6, libqt6gui6, libqt6widgets6, libqt6opengl6, "
           "libqt6openglwidgets6, libqt6printsupport6, libqt6test6, libvtk9.1")
  endif()
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "${apsida_depends}")
endif()
include(CPack)

# The package is made, listed, unpacked (installing it system-wide would be too intrusive for a
# test: dpkg -x into the build tree instead) and its programs run.
if(APSIDA_BUILD_TESTS)
  add_test(NAME installer.deb_installs_and_runs
           COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                   -DCPACK=${CMAKE_CPACK_COMMAND} -DVERSION=${PROJECT_VERSION}
                   -DWITH_DESKTOP=${APSIDA_BUILD_VIEWS}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/DebPackageTest.cmake)
  set_tests_properties(installer.deb_installs_and_runs PROPERTIES LABELS installer TIMEOUT 120
                       RUN_SERIAL ON)
endif()
