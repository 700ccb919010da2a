# jam_figures: the figures of Kawasaki & Miyazaki drawn from a sweep's tables: the sweep
# pipeline's reductions and fits (jam_sweep) as the renderer's plots (jam_viz). The renderer
# knows nothing of the paper; bench/repro_figures writes these as PNGs.
file(GLOB JAM_FIGURES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(jam_figures STATIC ${JAM_FIGURES_SOURCES})
target_link_libraries(jam_figures PUBLIC jam_sweep jam_viz PRIVATE jam_warnings)
