add_executable(monoscan
  main.cpp
  cmd_sim.cpp cmd_train.cpp cmd_scan.cpp cmd_eval.cpp cmd_features.cpp cmd_fit_range.cpp
  cmd_import.cpp cmd_calibrate.cpp cmd_mount.cpp cmd_camera_info.cpp cmd_map.cpp
  cmd_localize.cpp cmd_plan.cpp cmd_drive.cpp cmd_demo.cpp
  pixellaser_jobs.cpp importers.cpp import_common.cpp import_rgbd.cpp import_kitti.cpp
  import_images.cpp)
target_link_libraries(monoscan PRIVATE monoscan::pipeline monoscan::drive monoscan::io CLI11::CLI11)
target_compile_definitions(monoscan PRIVATE MONOSCAN_VERSION="${PROJECT_VERSION}")
monoscan_set_warnings(monoscan)
# No precompiled headers (docs/design-notes.md): in unity batches they saved no time and took
# 1.2 GB of disk per build folder.
