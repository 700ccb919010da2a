find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(jam_engine STATIC
  errors.cpp box.cpp configuration.cpp neighbor_list.cpp energy_model.cpp observables.cpp fire.cpp
  hessian.cpp newton.cpp thread_pool.cpp
  measure.cpp csv_table.cpp keys.cpp)
file(GLOB JAM_PROTOCOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/protocols/*.cpp)
target_sources(jam_engine PRIVATE ${JAM_PROTOCOL_SOURCES})
file(GLOB JAM_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp)
target_sources(jam_engine PRIVATE ${JAM_ANALYSIS_SOURCES})
target_include_directories(jam_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(jam_engine PUBLIC Eigen3::Eigen Threads::Threads PRIVATE jam_warnings)
target_compile_definitions(jam_engine PUBLIC EIGEN_MPL2_ONLY JAM_VERSION="${PROJECT_VERSION}")
