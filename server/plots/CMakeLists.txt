# Pictures of a run (final.png, displacement.png, monitors.png, energy.png), drawn from result.h5
# with PLplot's cairo PNG driver (libplplot-dev, plplot-driver-cairo): run_job draws them after
# result.h5 is complete, `slopesph plot` draws one again from any result.h5.
# plplot-c++ names only the C++ wrapper; the device list (plgDevs) is in the C library, plplot.
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++ plplot)

add_library(slopesph_plots canvas.cc particle_figure.cc result_reading.cc run_pictures.cc
                           series_figures.cc)
target_include_directories(slopesph_plots PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slopesph_plots PUBLIC slopesph_h5 PRIVATE PkgConfig::PLPLOT slopesph_warnings)
