# The eval jobs are compiled once for both the binary and the Python module
# (python/CMakeLists.txt), which links them (position-independent with it: CMakeLists.txt).
# cmd_scan.cpp is compiled for each: the binary's has `--rosbag-out` (MONOSCAN_WITH_ROS).
add_library(monoscan_cli_jobs OBJECT cmd_eval.cpp eval_jobs.cpp job_inputs.cpp reporting.cpp
            selfsup_jobs.cpp)
target_link_libraries(monoscan_cli_jobs PUBLIC monoscan::pipeline monoscan::io CLI11::CLI11
                      TBB::tbb)
target_compile_options(monoscan_cli_jobs PRIVATE -ffunction-sections -fdata-sections)
# Hidden, as the module's own code is: a shared object's exported functions are never left out.
set_target_properties(monoscan_cli_jobs PROPERTIES CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
monoscan_set_warnings(monoscan_cli_jobs)

add_executable(monoscan
  main.cpp $<TARGET_OBJECTS:monoscan_cli_jobs> cmd_scan.cpp
  cmd_sim.cpp cmd_train.cpp cmd_features.cpp cmd_fit_range.cpp
  cmd_import.cpp cmd_calibrate.cpp cmd_mount.cpp cmd_camera_info.cpp cmd_map.cpp
  cmd_localize.cpp motion_check.cpp cmd_plan.cpp cmd_drive.cpp cmd_demo.cpp
  importers.cpp import_common.cpp import_rgbd.cpp import_kitti.cpp
  import_images.cpp video_reader.cpp
  cmd_slam.cpp slam_input.cpp cmd_selfsup.cpp
  cmd_gp.cpp gp_jobs.cpp cmd_flood.cpp cmd_walls.cpp)
target_sources(monoscan PRIVATE cmd_report.cpp report_data.cpp)  # monoscan report
target_sources(monoscan PRIVATE cmd_cluster.cpp cluster_jobs.cpp cluster_run.cpp cluster_outputs.cpp cmd_fan_test.cpp)  # Zeltner
target_sources(monoscan PRIVATE scan_dispatch.cpp)  # train --method gp, scan --method flood
target_sources(monoscan PRIVATE cmd_travel.cpp)  # Maier et al. Table II travel time
target_sources(monoscan PRIVATE selfsup_grid.cpp train_knn_options.cpp)  # train --method selfsup
# monoscan label: a local web server, cpp-httplib (Debian libcpp-httplib-dev: a shared library
# whose pkg-config file gives the defines its ABI was built with); its header is kept out of the
# unity batches.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(Threads REQUIRED)
target_sources(monoscan PRIVATE cmd_label.cpp label_server.cpp label_suggestion.cpp)
set_source_files_properties(label_server.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(monoscan PRIVATE PkgConfig::HTTPLIB Threads::Threads)
target_link_libraries(monoscan PRIVATE monoscan::pipeline monoscan::localization monoscan::planning
                      monoscan::slam monoscan::drive monoscan::io CLI11::CLI11 TBB::tbb
                      ${CMAKE_DL_LIBS})
target_compile_definitions(monoscan PRIVATE MONOSCAN_VERSION="${PROJECT_VERSION}")
monoscan_set_warnings(monoscan)
# No precompiled headers (docs/design-notes.md): in unity batches they saved no time and took
# 1.2 GB of disk per build folder.

# OpenCV's videoio (FFmpeg, GStreamer: about 100 shared libraries) in a module that `import
# video` loads on first use, beside the binary (video_reader.hpp); building monoscan builds it.
add_library(monoscan_video MODULE video_module.cpp)
target_link_libraries(monoscan_video PRIVATE opencv_videoio opencv_core)
target_include_directories(monoscan_video PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(monoscan_video PROPERTIES PREFIX "" OUTPUT_NAME monoscan_video
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
monoscan_set_warnings(monoscan_video)
add_dependencies(monoscan monoscan_video)
# train --method autoencoder and cluster --model (Zeltner 3.2.2). libtorch is in a module that
# those two load on first use (autoencoder_module.hpp): linked into the binary it would cost
# every command 0.9 s and 160 MB at start. The module is built only with libtorch; it links the
# library's modules itself, so they are position-independent code (CMakeLists.txt).
target_sources(monoscan PRIVATE train_autoencoder.cpp autoencoder_loader.cpp)
if(MONOSCAN_WITH_TORCH)
  add_library(monoscan_autoencoder_module MODULE autoencoder_module.cpp train_autoencoder.cpp)
  target_link_libraries(monoscan_autoencoder_module PRIVATE monoscan::autoencoder monoscan::io
                        CLI11::CLI11)
  target_compile_definitions(monoscan_autoencoder_module PRIVATE MONOSCAN_AUTOENCODER_MODULE=1)
  set_target_properties(monoscan_autoencoder_module PROPERTIES PREFIX "" OUTPUT_NAME
                        monoscan_autoencoder LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                        CXX_VISIBILITY_PRESET hidden)
  monoscan_set_warnings(monoscan_autoencoder_module)
  add_dependencies(monoscan monoscan_autoencoder_module)
endif()
# import rosbag and scan --rosbag-out with MONOSCAN_WITH_ROS (docs/ros.md; bags in src/ros1).
if(MONOSCAN_WITH_ROS)
  target_sources(monoscan PRIVATE import_rosbag.cpp cmd_export.cpp)
  target_link_libraries(monoscan PRIVATE monoscan::ros1)
  target_compile_definitions(monoscan PRIVATE MONOSCAN_WITH_ROS=1)
endif()
target_sources(monoscan PRIVATE localize_jobs.cpp slam_jobs.cpp walls_jobs.cpp map_jobs.cpp)  # the commands' steps
# The commands' work moved out of their cmd_*.cpp files (docs/experiments/2026-12-24-command-files.md).
target_sources(monoscan PRIVATE sim_jobs.cpp drive_jobs.cpp travel_jobs.cpp mount_jobs.cpp
               camera_info_jobs.cpp flood_jobs.cpp feature_study_jobs.cpp)
target_sources(monoscan_cli_jobs PRIVATE scan_carmen_log.cpp)  # cmd_scan.cpp's, in both targets
