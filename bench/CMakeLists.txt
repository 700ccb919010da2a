file(GLOB JAM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# bench_aqs_budget starts from a trained state on disk (a checkpoint), the reproduction programs
# read sweep tables from disk: they need jam_io; repro_figures draws them with jam_viz.
if(NOT TARGET jam_io)
  list(FILTER JAM_BENCH_SOURCES EXCLUDE REGEX "(bench_aqs_budget|repro_report|repro_sweep|repro_figures)\\.cpp$")
endif()
if(NOT TARGET jam_figures)
  list(FILTER JAM_BENCH_SOURCES EXCLUDE REGEX "repro_figures\\.cpp$")
endif()
foreach(src ${JAM_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE jam_engine jam_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
endforeach()
target_link_libraries(bench_protocols PRIVATE jam_sweep)  # writes a sweep's replica table
if(TARGET jam_io)
  target_link_libraries(bench_aqs_budget PRIVATE jam_io)
  target_link_libraries(repro_report PRIVATE jam_io jam_sweep)
  # --skip reads a replica table, --states writes each replica's phi_J0 state as a checkpoint,
  # --resume keeps a sweep's saved progress.
  target_link_libraries(repro_sweep PRIVATE jam_io jam_par)
  if(TARGET jam_figures)
    target_link_libraries(repro_figures PRIVATE jam_figures jam_io)
  endif()
endif()
# bench_factor compares CHOLMOD with Eigen's factorisations when SuiteSparse is installed (it is
# not a dependency of jamscope).
find_path(JAM_CHOLMOD_INCLUDE cholmod.h PATH_SUFFIXES suitesparse)
find_library(JAM_CHOLMOD_LIB cholmod)
if(JAM_CHOLMOD_INCLUDE AND JAM_CHOLMOD_LIB)
  target_include_directories(bench_factor PRIVATE ${JAM_CHOLMOD_INCLUDE})
  target_link_libraries(bench_factor PRIVATE ${JAM_CHOLMOD_LIB})
  target_compile_definitions(bench_factor PRIVATE JAM_BENCH_HAVE_CHOLMOD=1)
endif()
