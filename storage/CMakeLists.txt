# jam_io: storage beside the engine (it links jam_engine; the engine knows nothing of it): HDF5
# run files (H5MD), checkpoints, LAMMPS/XYZ/CSV imports and exports, CSV tables on disk (plain or
# gzipped) and a sweep directory's tables. The target keeps the name of its namespace, jam::io,
# and of its switch JAM_BUILD_IO.
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(ZLIB REQUIRED)  # gzipped CSV tables (read_csv_table)

add_library(jam_io STATIC
  hdf5_handles.cpp hdf5_rows.cpp schedule.cpp run_writer.cpp run_truncate.cpp run_reader.cpp run_layout.cpp checkpoint.cpp
  protocol_checkpoints.cpp text_io.cpp lammps.cpp xyz.cpp csv.cpp table_files.cpp)
target_link_libraries(jam_io PUBLIC jam_engine PRIVATE ZLIB::ZLIB jam_warnings)
if(TARGET hdf5::hdf5)
  target_link_libraries(jam_io PUBLIC hdf5::hdf5)
else()
  target_include_directories(jam_io SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
  target_compile_definitions(jam_io PUBLIC ${HDF5_DEFINITIONS})
  target_link_libraries(jam_io PUBLIC ${HDF5_C_LIBRARIES})
endif()
