file(GLOB IO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(ZLIB REQUIRED)  # writes the gzipped table read_csv_table reads
jam_add_test(io_tests LIBS jam_io jam_sweep ZLIB::ZLIB SOURCES ${IO_TEST_SOURCES} ${PROJECT_SOURCE_DIR}/tests/support/fixtures.cpp)
target_include_directories(io_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(io_tests PRIVATE JAM_IO_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/io"
                           JAM_FIGURE_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/figures")
