# lpctl_add_library(<name> <folder>
#     [STATIC] [INTERNAL]
#     [SOURCES <glob>...]          # relative to <folder>; default *.cpp
#     [EXCLUDE_SOURCES <file>...]  # relative to <folder>, e.g. main.cpp
#     [PUBLIC_LINK <item>...] [PRIVATE_LINK <item>...]
#     [HEADER_EXCLUDE <pattern>...])  # folders/files of <folder> whose headers are not installed
#
# The library boilerplate of the source folders, in one place: target lpctl_<name> from the
# globbed sources (CONFIGURE_DEPENDS, so new files need no CMake edit), include paths rooted at
# the repository (#include "lp/model/Model.h"), the project's warnings for our own code only, and
#   - unless INTERNAL: the alias lpctl::<name>, export name <name> in the lpctlTargets export set
#     (find_package(lpctl) -> lpctl::<name>), install of the library and of <folder>'s headers
#     under include/lpctl/<folder> (the installed include path is include/lpctl);
#   - INTERNAL: a build-tree-only library (not installed, not exported), e.g. lpctl_app.
# STATIC forces a static library; otherwise BUILD_SHARED_LIBS decides. Folder-specific settings
# (compile options, definitions) follow the call on the target lpctl_<name>.
include_guard(GLOBAL)

function(lpctl_add_library name folder)
  cmake_parse_arguments(PARSE_ARGV 2 ARG "STATIC;INTERNAL" ""
                        "SOURCES;EXCLUDE_SOURCES;PUBLIC_LINK;PRIVATE_LINK;HEADER_EXCLUDE")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "lpctl_add_library(${name}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  set(dir ${PROJECT_SOURCE_DIR}/${folder})
  if(NOT ARG_SOURCES)
    set(ARG_SOURCES *.cpp)
  endif()
  set(globs)
  foreach(pattern IN LISTS ARG_SOURCES)
    list(APPEND globs ${dir}/${pattern})
  endforeach()
  file(GLOB sources CONFIGURE_DEPENDS ${globs})
  foreach(file IN LISTS ARG_EXCLUDE_SOURCES)
    list(REMOVE_ITEM sources ${dir}/${file})
  endforeach()
  if(NOT sources)
    message(FATAL_ERROR "lpctl_add_library(${name}): no sources match ${globs}")
  endif()

  set(target lpctl_${name})
  set(kind)
  if(ARG_STATIC)
    set(kind STATIC)
  endif()
  add_library(${target} ${kind} ${sources})
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_LINK}
                        PRIVATE ${ARG_PRIVATE_LINK} $<BUILD_INTERFACE:lpctl_warnings>)
  if(ARG_INTERNAL)
    target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
    return()
  endif()

  add_library(lpctl::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/lpctl>)
  install(TARGETS ${target} EXPORT lpctlTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  set(excludes)
  foreach(pattern IN LISTS ARG_HEADER_EXCLUDE)
    list(APPEND excludes PATTERN ${pattern} EXCLUDE)
  endforeach()
  install(DIRECTORY ${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lpctl/${folder}
    FILES_MATCHING PATTERN "*.h" ${excludes})
endfunction()
