file(GLOB SWEEP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
jam_add_test(sweep_tests LIBS jam_sweep SOURCES ${SWEEP_TEST_SOURCES}
             ${PROJECT_SOURCE_DIR}/tests/support/fixtures.cpp)
target_include_directories(sweep_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
