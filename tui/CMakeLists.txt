# jam_tui: the console (command language, session, REPL, dashboard); `jamscope` is a thin main.
set(CURSES_NEED_WIDE TRUE)
find_package(Curses REQUIRED)
find_library(JAM_READLINE_LIB readline REQUIRED)
find_path(JAM_READLINE_INCLUDE readline/readline.h REQUIRED)

# Demo scripts compiled in (one source of truth: assets/demos/*.jam).
file(GLOB JAM_DEMO_SCRIPTS CONFIGURE_DEPENDS ${JAM_ASSETS_DIR}/demos/*.jam)
# Their text is read here, so editing one must re-run the configure step.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${JAM_DEMO_SCRIPTS})
set(demo_header "// Generated from assets/demos by tui/CMakeLists.txt. Do not edit.\n#pragma once\n")
string(APPEND demo_header "namespace jam::tui {\nstruct DemoScript { const char* name; const char* text; };\n")
string(APPEND demo_header "inline constexpr DemoScript kDemoScripts[] = {\n")
foreach(script ${JAM_DEMO_SCRIPTS})
  get_filename_component(demo_name ${script} NAME_WE)
  file(READ ${script} demo_text)
  string(APPEND demo_header "  {\"${demo_name}\", R\"JAMDEMO(${demo_text})JAMDEMO\"},\n")
endforeach()
string(APPEND demo_header "};\n}  // namespace jam::tui\n")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/tui_demo_scripts.hpp
     CONTENT "${demo_header}" @ONLY)

# One folder per role: language/, session/, commands/, outputs/, frontends/.
file(GLOB_RECURSE JAM_TUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM JAM_TUI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/frontends/main.cpp)
add_library(jam_tui STATIC ${JAM_TUI_SOURCES})
target_include_directories(jam_tui PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CURSES_INCLUDE_DIRS}
                           ${JAM_READLINE_INCLUDE} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(jam_tui PUBLIC jam_engine Threads::Threads
                      PRIVATE ${CURSES_LIBRARIES} ${JAM_READLINE_LIB} jam_warnings)
target_compile_definitions(jam_tui PRIVATE JAM_ASSETS_DIR="${JAM_ASSETS_DIR}")

# The storage and renderer layers are optional at build time: the console reports "not built"
# for the commands that need them.
if(TARGET jam_io)
  target_link_libraries(jam_tui PUBLIC jam_io)
  target_compile_definitions(jam_tui PUBLIC JAM_TUI_HAVE_IO=1)
endif()
if(TARGET jam_viz)
  target_link_libraries(jam_tui PUBLIC jam_viz)
  target_compile_definitions(jam_tui PUBLIC JAM_TUI_HAVE_VIZ=1)
endif()

add_executable(jamscope frontends/main.cpp)
target_link_libraries(jamscope PRIVATE jam_tui jam_warnings)

# Fuzz targets (tests/fuzz; the top level does not know them): clang only, opt-in.
option(JAM_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(JAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "JAM_FUZZ needs clang: CC=clang CXX=clang++ (see tests/fuzz/run.sh)")
  endif()
  # Coverage instrumentation for the code under test, so libFuzzer is guided through it.
  foreach(t jam_tui jam_io)
    if(TARGET ${t})
      target_compile_options(${t} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
    endif()
  endforeach()
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${CMAKE_BINARY_DIR}/tests/fuzz)
endif()
