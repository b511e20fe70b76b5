# The layering, enforced (docs/ARCHITECTURE.md "Layers are targets", shared/design.md): which
# project layer may include which, the parts of core, the third-party headers each layer may
# include, and the length of a source file. Every violation is printed as
#   FILE:LINE: #include "x" — <layer> may not include <layer>
# and the script fails after listing them all.
#
# Run as: cmake -DROOT=<source dir> [-DQT_INCLUDE_DIR=<Qt 6 include root>] -P CheckLayering.cmake
# QT_INCLUDE_DIR (the folder holding QtCore/, QtGui/, …) tells a class header such as <QTableView>
# its Qt module; without it such a header counts as Qt of an unknown module.
cmake_policy(VERSION 3.25)
if(NOT ROOT OR NOT IS_DIRECTORY "${ROOT}")
  message(FATAL_ERROR "CheckLayering.cmake: pass -DROOT=<source dir> (got '${ROOT}')")
endif()
get_filename_component(ROOT "${ROOT}" ABSOLUTE)

# ---------------------------------------------------------------------------------------------
# The tables
# ---------------------------------------------------------------------------------------------

# The project's layers, lowest first, each with the layers it may include (its own files always).
# tests/ and installer/ are exempt; a layer whose folder does not exist yet is simply empty.
function(apsida_layer layer)
  foreach(dep ${ARGN})
    if(NOT dep IN_LIST APSIDA_LAYERS)
      message(FATAL_ERROR "CheckLayering.cmake: layer ${layer} names ${dep}, which is not below it")
    endif()
  endforeach()
  set(APSIDA_LAYERS ${APSIDA_LAYERS} ${layer} PARENT_SCOPE)
  set(layer.${layer}.may ${ARGN} PARENT_SCOPE)
endfunction()
#            layer     may include
apsida_layer(core)
apsida_layer(geodesy   core)
apsida_layer(io        core)
apsida_layer(text      io core)
apsida_layer(report    text io core)
apsida_layer(views     text geodesy io core)
apsida_layer(run       report text geodesy io core)
apsida_layer(app       run views report text geodesy io core)
# Of report, run sees the modules' interfaces only (the passport, the plan): loaded on demand.
set(layer.run.only.report report/PassportReport.h report/PlanReport.h)

# What a layer may include from outside the project. A scope is a layer or a glob of paths
# (views/*.h, where * spans folders too); `NOT` names libraries it may not include, `ONLY` the only
# ones it may, `QT` the only Qt modules it may; EXCEPT lists files the rule leaves out. Libraries
# are named as apsida_library() below names a header: std, Eigen, GeographicLib, QtCore, QtGui,
# QtWidgets, … (Qt* is any Qt module), VTK, PROJ, nlohmann_json, pugixml, fast_float, CLI11,
# GTest, benchmark, iconv; a single header as <fstream>; any other header (POSIX, …) as itself.
set(APSIDA_RULES "")
function(apsida_rule scope)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "WHY" "NOT;ONLY;QT;EXCEPT")
  list(LENGTH APSIDA_RULES n)
  foreach(kind NOT ONLY QT)
    if(arg_${kind})
      set(rule.${n}.kind ${kind} PARENT_SCOPE)
      set(rule.${n}.items ${arg_${kind}} PARENT_SCOPE)
    endif()
  endforeach()
  set(rule.${n}.scope ${scope} PARENT_SCOPE)
  set(rule.${n}.except ${arg_EXCEPT} PARENT_SCOPE)
  set(rule.${n}.why "${arg_WHY}" PARENT_SCOPE)
  set(APSIDA_RULES ${APSIDA_RULES} ${n} PARENT_SCOPE)
endfunction()
apsida_rule(core ONLY std Eigen GeographicLib
            WHY "core: the standard library, Eigen and GeographicLib only")
apsida_rule(core NOT <fstream> <filesystem> WHY "core opens no files")
apsida_rule(geodesy NOT Qt* VTK)
apsida_rule(geodesy NOT <fstream> <filesystem> WHY "geodesy opens no files; PROJ reads its proj.db")
apsida_rule(geodesy NOT PROJ EXCEPT geodesy/ProjContext.h
            WHY "proj.h only in geodesy/ProjContext.h, so that no header hands PROJ's C API on")
apsida_rule(io NOT Qt* VTK)
apsida_rule(text QT QtCore WHY "text: Qt Core only (the CLI words its messages without Qt Gui)")
apsida_rule(text NOT VTK)
apsida_rule(report NOT VTK)
apsida_rule(report QT QtCore QtGui WHY "report: Qt Core and Gui only, no widgets")
apsida_rule(views/*.h NOT VTK WHY "VTK only in views/*.cpp: headers forward-declare")
apsida_rule(run NOT VTK)
apsida_rule(run QT QtCore WHY "run: Qt Core only")

# core includes <cstdio> for snprintf only: any other of its functions (files, printing) is
# flagged where it is used.
set(stdio_functions
    fopen freopen fclose fflush setbuf setvbuf fread fwrite fgetc getc fgets fputc putc fputs getchar
    gets putchar puts ungetc scanf fscanf sscanf vscanf vfscanf vsscanf printf fprintf sprintf
    vprintf vfprintf vsprintf perror ftell fgetpos fseek fsetpos rewind clearerr feof ferror tmpfile
    tmpnam)
string(JOIN "|" stdio_functions ${stdio_functions})
set(core_stdio_regex "(^|[^A-Za-z0-9_])((${stdio_functions})[ \t]*\\(|FILE[ \t]*\\*|(stdin|stdout|stderr)([^A-Za-z0-9_]|$))")

# No source file longer than this (the anchors' 3,000-line files are what to avoid).
set(max_lines 800)
set(length_layers core geodesy io text report views run app tests)
# Allowed for now, each as path:the length it may not exceed. An entry must go as soon as its file
# is back under max_lines or gone (the check fails until it is).
set(long_files_allowed "")

# The parts of core and the parts each may include: the apsida_core_part(part deps...) calls of
# core/CMakeLists.txt, the one place they are written.
set(core_parts "")
if(EXISTS "${ROOT}/core/CMakeLists.txt")
  file(READ "${ROOT}/core/CMakeLists.txt" core_cmake)
  string(REGEX REPLACE "#[^\n]*" "" core_cmake "${core_cmake}")
  string(REGEX MATCHALL "(^|\n)[ \t]*apsida_core_part[ \t]*\\([^)]*\\)" calls "${core_cmake}")
  foreach(call ${calls})
    string(REGEX REPLACE ".*apsida_core_part[ \t]*\\(([^)]*)\\)" "\\1" args "${call}")
    string(REGEX REPLACE "[ \t\r\n]+" ";" args "${args}")
    list(REMOVE_ITEM args "")
    list(POP_FRONT args part)
    list(APPEND core_parts ${part})
    set(part.${part}.may ${args})
  endforeach()
endif()

# ---------------------------------------------------------------------------------------------
# Naming a header's library
# ---------------------------------------------------------------------------------------------
set(std_headers
    algorithm any array atomic barrier bit bitset charconv chrono codecvt compare complex concepts
    condition_variable coroutine deque exception execution expected filesystem format
    forward_list fstream functional future generator initializer_list iomanip ios iosfwd
    iostream istream iterator latch limits list locale map mdspan memory memory_resource mutex
    new numbers numeric optional ostream print queue random ranges ratio regex scoped_allocator
    semaphore set shared_mutex source_location span spanstream sstream stack stacktrace stdexcept
    stop_token streambuf string string_view strstream syncstream system_error thread tuple
    type_traits typeindex typeinfo unordered_map unordered_set utility valarray variant vector
    version cassert cctype cerrno cfenv cfloat cinttypes climits clocale cmath csetjmp csignal
    cstdarg cstddef cstdint cstdio cstdlib cstring ctime cuchar cwchar cwctype)
set(qt_modules "")
if(QT_INCLUDE_DIR AND IS_DIRECTORY "${QT_INCLUDE_DIR}/QtCore")
  file(GLOB qt_dirs LIST_DIRECTORIES true RELATIVE "${QT_INCLUDE_DIR}" "${QT_INCLUDE_DIR}/Qt*")
  # Core and Gui first: a header in both Gui and a module above it (a compatibility header) is
  # Gui's.
  set(qt_modules QtCore QtGui)
  foreach(d ${qt_dirs})
    if(IS_DIRECTORY "${QT_INCLUDE_DIR}/${d}" AND NOT d IN_LIST qt_modules)
      list(APPEND qt_modules ${d})
    endif()
  endforeach()
endif()

# The library of an external header, in <out>.
function(apsida_library header out)
  string(MAKE_C_IDENTIFIER "${header}" key)
  if(DEFINED CACHE_LIB_${key})
    set(${out} ${CACHE_LIB_${key}} PARENT_SCOPE)
    return()
  endif()
  set(lib "<${header}>")
  if(header IN_LIST std_headers)
    set(lib std)
  elseif(header MATCHES "^([a-z]+)\\.h$" AND "c${CMAKE_MATCH_1}" IN_LIST std_headers)
    set(lib std)
  elseif(header MATCHES "^(unsupported/)?Eigen/")
    set(lib Eigen)
  elseif(header MATCHES "^GeographicLib/")
    set(lib GeographicLib)
  elseif(header MATCHES "^(vtk|QVTK)" OR header MATCHES "^vtk-[0-9.]+/")
    set(lib VTK)
  elseif(header MATCHES "^(Qt[A-Za-z0-9]+)/")
    set(lib ${CMAKE_MATCH_1})
  elseif(header MATCHES "^(Q[A-Za-z0-9]+|q[a-z0-9_]+\\.h)$")
    set(lib Qt)
    if(header IN_LIST qt_modules)
      set(lib ${header})
    else()
      foreach(m ${qt_modules})
        if(EXISTS "${QT_INCLUDE_DIR}/${m}/${header}")
          set(lib ${m})
          break()
        endif()
      endforeach()
    endif()
  elseif(header MATCHES "^proj(_[a-z_]+)?\\.h$" OR header MATCHES "^proj/")
    set(lib PROJ)
  elseif(header MATCHES "^nlohmann/")
    set(lib nlohmann_json)
  elseif(header MATCHES "^pugi(xml|config)\\.hpp$")
    set(lib pugixml)
  elseif(header MATCHES "^fast_float/")
    set(lib fast_float)
  elseif(header MATCHES "^CLI/")
    set(lib CLI11)
  elseif(header MATCHES "^g(test|mock)/")
    set(lib GTest)
  elseif(header MATCHES "^benchmark/")
    set(lib benchmark)
  elseif(header STREQUAL "iconv.h")
    set(lib iconv)
  endif()
  set(CACHE_LIB_${key} ${lib} PARENT_SCOPE)
  set(${out} ${lib} PARENT_SCOPE)
endfunction()

# The first of the rule's items (libraries as Qt* style globs, or single headers) that a header of
# a library is, in <out>: its name in a message; empty when none is.
function(apsida_match lib header items out)
  foreach(item ${items})
    string(REPLACE "*" ".*" re "${item}")
    if(item STREQUAL "<${header}>" OR (NOT item MATCHES "^<" AND lib MATCHES "^${re}$"))
      if(NOT item MATCHES "^<")
        set(item ${lib})
      endif()
      set(${out} "${item}" PARENT_SCOPE)
      return()
    endif()
  endforeach()
  set(${out} "" PARENT_SCOPE)
endfunction()

# ---------------------------------------------------------------------------------------------
# The check
# ---------------------------------------------------------------------------------------------
set(violations "")
set(notes "")
macro(violation text)
  list(APPEND violations "${text}")
endmacro()

set(checked 0)
set(checked_layers "")
foreach(layer ${APSIDA_LAYERS} tests)
  if(NOT IS_DIRECTORY "${ROOT}/${layer}")
    continue()
  endif()
  file(GLOB_RECURSE files LIST_DIRECTORIES false "${ROOT}/${layer}/*.h" "${ROOT}/${layer}/*.hpp"
       "${ROOT}/${layer}/*.cpp" "${ROOT}/${layer}/*.h.in")
  list(SORT files)
  foreach(f ${files})
    file(RELATIVE_PATH rel "${ROOT}" "${f}")
    get_filename_component(dir "${f}" DIRECTORY)
    file(READ "${f}" content)
    # One list element per line: the characters CMake's lists treat specially go first.
    string(REPLACE ";" "" content "${content}")
    string(REPLACE "\\" "/" content "${content}")
    string(REPLACE "[" "(" content "${content}")
    string(REPLACE "]" ")" content "${content}")
    string(REPLACE "\r" "" content "${content}")
    string(REPLACE "\n" ";" lines "${content}")
    list(LENGTH lines nlines)
    if(content MATCHES "\n$")
      math(EXPR nlines "${nlines} - 1")
    endif()

    # Length: the project's own sources, tests included.
    if(rel MATCHES "\\.(h|cpp)$" AND layer IN_LIST length_layers)
      set(allowed "")
      foreach(entry ${long_files_allowed})
        string(REGEX REPLACE ":[0-9]+$" "" path "${entry}")
        if(path STREQUAL rel)
          string(REGEX REPLACE "^.*:" "" allowed "${entry}")
        endif()
      endforeach()
      if(allowed AND nlines LESS_EQUAL max_lines)
        violation("${f}: ${nlines} lines — under ${max_lines} now: remove it from long_files_allowed in tests/CheckLayering.cmake")
      elseif(allowed AND nlines GREATER allowed)
        violation("${f}: ${nlines} lines — over ${max_lines} and over the ${allowed} it is allowed for now: split it")
      elseif(allowed)
        list(APPEND notes "${rel}: ${nlines} lines, over ${max_lines}: allowed for now (long_files_allowed)")
      elseif(nlines GREATER max_lines)
        violation("${f}: ${nlines} lines — a source file has at most ${max_lines}: split it")
      endif()
    endif()
    if(layer STREQUAL "tests")
      continue()  # exempt from the layering
    endif()
    math(EXPR checked "${checked} + 1")
    if(NOT layer IN_LIST checked_layers)
      list(APPEND checked_layers ${layer})
    endif()

    # The file's core part, and the rules whose scope it is in.
    set(part "")
    if(layer STREQUAL "core")
      if(rel MATCHES "^core/([^/]+)/")
        set(part ${CMAKE_MATCH_1})
      endif()
      if(NOT part OR NOT part IN_LIST core_parts)
        violation("${f}:1: core/${part} is no part of core: add apsida_core_part(${part} ...) to core/CMakeLists.txt")
        set(part "")  # its includes are not judged against parts it has none of
      endif()
    endif()
    set(rules "")
    foreach(r ${APSIDA_RULES})
      set(scope ${rule.${r}.scope})
      if(scope MATCHES "/")
        string(REPLACE "." "\\." re "${scope}")
        string(REPLACE "*" ".*" re "${re}")  # views/*.h: its subfolders' headers too
        if(NOT rel MATCHES "^${re}$")
          continue()
        endif()
      elseif(NOT scope STREQUAL layer)
        continue()
      endif()
      if(rel IN_LIST rule.${r}.except)
        continue()
      endif()
      list(APPEND rules ${r})
    endforeach()

    set(n 0)
    foreach(line IN LISTS lines)
      math(EXPR n "${n} + 1")
      if(layer STREQUAL "core")
        string(REGEX REPLACE "//.*" "" code "${line}")
        if(code MATCHES "${core_stdio_regex}")
          string(STRIP "${code}" code)
          violation("${f}:${n}: ${code} — core opens no files and prints nothing (<cstdio> for snprintf only)")
        endif()
      endif()
      if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*([<\"])([^>\"]+)[>\"]")
        continue()
      endif()
      set(quote "${CMAKE_MATCH_1}")
      set(header "${CMAKE_MATCH_2}")
      if(quote STREQUAL "<")
        set(shown "#include <${header}>")
      else()
        set(shown "#include \"${header}\"")
      endif()

      # A project header: beside the file, or from the root (generated headers, app/Version.h,
      # need not exist).
      set(target "")
      if(quote STREQUAL "\"" AND EXISTS "${dir}/${header}")
        get_filename_component(abs "${dir}/${header}" ABSOLUTE)
        file(RELATIVE_PATH target "${ROOT}" "${abs}")
        if(target MATCHES "^\\.\\./")
          set(target "")
        endif()
      endif()
      if(NOT target AND header MATCHES "^([^/]+)/")
        if(CMAKE_MATCH_1 IN_LIST APSIDA_LAYERS OR CMAKE_MATCH_1 MATCHES "^(tests|installer)$")
          get_filename_component(abs "${ROOT}/${header}" ABSOLUTE)
          file(RELATIVE_PATH target "${ROOT}" "${abs}")
        endif()
      endif()

      if(target)
        string(REGEX REPLACE "/.*" "" to "${target}")
        if(NOT to STREQUAL layer)
          if(NOT to IN_LIST layer.${layer}.may)
            violation("${f}:${n}: ${shown} — ${layer} may not include ${to}")
          elseif(DEFINED layer.${layer}.only.${to} AND NOT target IN_LIST layer.${layer}.only.${to})
            string(REPLACE ";" ", " only "${layer.${layer}.only.${to}}")
            violation("${f}:${n}: ${shown} — ${layer} may not include ${to} (only ${only})")
          endif()
        elseif(layer STREQUAL "core" AND part)
          set(to_part "")
          if(target MATCHES "^core/([^/]+)/")
            set(to_part ${CMAKE_MATCH_1})
          endif()
          if(NOT to_part STREQUAL part AND NOT to_part IN_LIST part.${part}.may)
            violation("${f}:${n}: ${shown} — core/${part} may not include core/${to_part}")
          endif()
        endif()
        continue()
      endif()

      # A third-party or system header.
      apsida_library("${header}" lib)
      foreach(r ${rules})
        set(kind ${rule.${r}.kind})
        set(name "")
        if(kind STREQUAL "NOT")
          apsida_match("${lib}" "${header}" "${rule.${r}.items}" name)
        elseif(kind STREQUAL "ONLY")
          apsida_match("${lib}" "${header}" "${rule.${r}.items}" ok)
          if(NOT ok)
            set(name ${lib})
          endif()
        elseif(kind STREQUAL "QT" AND lib MATCHES "^Qt" AND NOT lib IN_LIST rule.${r}.items)
          set(name ${lib})
          if(lib STREQUAL "Qt")
            set(name "Qt (a module not known here: pass -DQT_INCLUDE_DIR)")
          endif()
        endif()
        set(why "")
        if(rule.${r}.why)
          set(why " (${rule.${r}.why})")
        endif()
        if(name)
          violation("${f}:${n}: ${shown} — ${rule.${r}.scope} may not include ${name}${why}")
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()

foreach(entry ${long_files_allowed})
  string(REGEX REPLACE ":[0-9]+$" "" path "${entry}")
  if(NOT EXISTS "${ROOT}/${path}")
    violation("${ROOT}/${path}: no such file — remove it from long_files_allowed in tests/CheckLayering.cmake")
  endif()
endforeach()
foreach(note ${notes})
  message(STATUS "layering: ${note}")
endforeach()
if(violations)
  list(LENGTH violations nv)
  string(REPLACE ";" "\n" text "${violations}")
  message(NOTICE "${text}")
  message(FATAL_ERROR "layering violated: ${nv} finding(s) above (tests/CheckLayering.cmake)")
endif()
string(REPLACE ";" ", " checked_layers "${checked_layers}")
message(STATUS "layering: ${checked} files of ${checked_layers} checked")
