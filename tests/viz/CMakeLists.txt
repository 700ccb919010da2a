file(GLOB VIZ_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The figure tests read sweep tables from disk through storage.
if(NOT TARGET jam_io)
  return()
endif()
jam_add_test(viz_tests LIBS jam_viz jam_io jam_figures SOURCES ${VIZ_TEST_SOURCES})
# Small sweep tables for test_figures.cpp.
get_filename_component(JAM_FIGURE_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../data/figures ABSOLUTE)
target_compile_definitions(viz_tests PRIVATE JAM_FIGURE_DATA_DIR="${JAM_FIGURE_DATA_DIR}")
