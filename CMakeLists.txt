cmake_minimum_required(VERSION 3.25)
project(jamscope VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(JAM_BUILD_VIZ "Build the offscreen renderer (OSMesa, libav, ImGui)" ON)
option(JAM_BUILD_IO "Build HDF5 storage and importers" ON)
option(JAM_BUILD_TUI "Build the console and the jamscope executable" ON)
option(JAM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(JAM_WERROR "Treat warnings as errors" OFF)
option(JAM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(JAM_MPI "Build MPI ensemble support (OpenMPI)" ON)
option(JAM_PYTHON "Build the Python module jamscope (pybind11, for /usr/bin/python3 with numpy; skipped with a message when they are missing)" ON)

# Bit-for-bit reproducibility across builds: no fused multiply-add contraction.
add_library(jam_warnings INTERFACE)
target_compile_options(jam_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                       -ffp-contract=off -fno-math-errno $<$<BOOL:${JAM_WERROR}>:-Werror>)
# GCC 12 at -O3 reports -Wrestrict inside std::string (GCC bug 105329) and -Warray-bounds on
# Eigen's fixed-size integer vectors (bug 106199): false positives that -Werror would turn into
# build failures.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(jam_warnings INTERFACE -Wno-restrict -Wno-array-bounds)
endif()
if(JAM_SANITIZE)
  target_compile_options(jam_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(jam_warnings INTERFACE -fsanitize=address,undefined)
  # Every executable (not the static libraries) gets the runtime's default options.
  target_sources(jam_warnings INTERFACE
    $<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:${CMAKE_CURRENT_SOURCE_DIR}/cmake/sanitizer_default_options.cpp>)
endif()

set(JAM_ASSETS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)

add_subdirectory(engine)
if(JAM_BUILD_IO AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/storage/CMakeLists.txt)
  add_subdirectory(storage)
endif()
add_subdirectory(sweep)  # on the engine and, when built, storage
add_subdirectory(mpi)
if(JAM_BUILD_VIZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/viz/CMakeLists.txt)
  add_subdirectory(viz)
endif()
if(TARGET jam_viz AND TARGET jam_io)
  add_subdirectory(figures)  # the paper's figures: the sweep pipeline drawn by the renderer
endif()
if(JAM_BUILD_TUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tui/CMakeLists.txt)
  add_subdirectory(tui)
  target_link_libraries(jam_tui PUBLIC jam_par)  # sweeps across MPI ranks
endif()
add_subdirectory(bench)
if(JAM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(JAM_PYTHON)
  add_subdirectory(python)  # after tui and enable_testing(): its tests run the console too
endif()
