# jam_viz: offscreen rendering (OSMesa or EGL surfaceless, both dlopen()ed at run time, so no
# binary links libGL or libOSMesa), ImGui overlay drawn by our own GL pipeline, PNG (libpng),
# movies (libavcodec/libavformat/libswscale).
pkg_check_modules(JAM_IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(JAM_AV REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
pkg_check_modules(JAM_PNG REQUIRED IMPORTED_TARGET libpng)

# Shaders live in assets/shaders and are compiled into the library (no path lookup at run time).
set(JAM_SHADERS disk.vert:kDiskVert disk.frag:kDiskFrag segment.vert:kSegmentVert
    segment.frag:kSegmentFrag textured.vert:kTexturedVert textured.frag:kTexturedFrag)
set(shader_header "// Generated from assets/shaders by viz/CMakeLists.txt. Do not edit.\n")
string(APPEND shader_header "#pragma once\nnamespace jam::viz::shaders {\n")
foreach(entry ${JAM_SHADERS})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 file)
  list(GET parts 1 var)
  file(READ ${JAM_ASSETS_DIR}/shaders/${file} src)
  string(APPEND shader_header "inline constexpr const char* ${var} = R\"JAMGLSL(${src})JAMGLSL\";\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${JAM_ASSETS_DIR}/shaders/${file})
endforeach()
string(APPEND shader_header "}  // namespace jam::viz::shaders\n")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/viz_shaders.hpp
     CONTENT "${shader_header}")

file(GLOB JAM_VIZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(jam_viz STATIC ${JAM_VIZ_SOURCES})
target_include_directories(jam_viz PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(jam_viz PRIVATE JAM_ASSETS_DIR="${JAM_ASSETS_DIR}")
target_link_libraries(jam_viz PUBLIC jam_engine PkgConfig::JAM_IMGUI PkgConfig::JAM_AV
                      PRIVATE PkgConfig::JAM_PNG stb ${CMAKE_DL_LIBS} jam_warnings)

add_executable(bench_render bench/bench_render.cpp)
target_link_libraries(bench_render PRIVATE jam_viz jam_warnings)
