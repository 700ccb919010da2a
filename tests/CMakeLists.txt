find_package(GTest REQUIRED)
include(GoogleTest)

# jam_add_test(NAME LIBS... SOURCES ...): one GoogleTest executable per layer.
# Tests labelled "slow" (name contains "Slow") are excluded from CI's default run (ctest -LE slow).
function(jam_add_test name)
  cmake_parse_arguments(T "" "" "LIBS;SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main jam_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE JAM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                             JAM_ASSETS_DIR="${JAM_ASSETS_DIR}")
  gtest_discover_tests(${name} TEST_FILTER "-*Slow*" PROPERTIES LABELS "${name}" DISCOVERY_TIMEOUT 60)
  gtest_discover_tests(${name} TEST_FILTER "*Slow*" TEST_SUFFIX ".slow" PROPERTIES LABELS "slow" DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB ENGINE_TEST_SOURCES CONFIGURE_DEPENDS engine/*.cpp)
jam_add_test(engine_tests LIBS jam_engine SOURCES ${ENGINE_TEST_SOURCES} support/fixtures.cpp)

# The layering rule (tools/check-layering) on the checkout, and on a copy with violations put in.
add_test(NAME layering.check_layering
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering/test_check_layering.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(layering.check_layering PROPERTIES LABELS layering TIMEOUT 300)

# repro_report on a table that lacks a column: exit 1 and the reader's message (file, column),
# not an abort.
if(TARGET repro_report)
  add_test(NAME bench.repro_report_names_a_broken_table
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/repro_report_broken_table.sh
                   $<TARGET_FILE:repro_report> ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set_tests_properties(bench.repro_report_names_a_broken_table PROPERTIES LABELS bench TIMEOUT 60)
endif()

foreach(layer io sweep viz tui par)
  if(TARGET jam_${layer} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
