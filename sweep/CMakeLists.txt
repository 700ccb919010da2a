# jam_sweep: the sweep pipeline on the engine: ensembles of replicas over seeds and densities
# (ensemble.*), their records and CSV tables (records.*), the seed means (mean_error.hpp), the
# reductions and fits the figures and the reproduction report share (fits.*, curves.*), the
# paper's numbers (paper.hpp), the replica wire codec and, with the storage library, the saved
# progress of a sweep (progress_store.*: checkpoints in HDF5). No GL, no MPI.
add_library(jam_sweep STATIC ensemble.cpp records.cpp fits.cpp curves.cpp replica_codec.cpp
            progress_store.cpp)
target_include_directories(jam_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(jam_sweep PUBLIC jam_engine PRIVATE jam_warnings)
if(TARGET jam_io)
  target_link_libraries(jam_sweep PUBLIC jam_io)
  target_compile_definitions(jam_sweep PRIVATE JAM_SWEEP_HAVE_IO=1)
endif()
