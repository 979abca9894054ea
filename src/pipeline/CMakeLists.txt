monoscan_add_module(pipeline
  SOURCES pixellaser.cpp pixellaser_training.cpp raw_offset.cpp feature_study.cpp illumination.cpp evaluation.cpp frame_truth.cpp patch_evaluation.cpp selfsup_online.cpp flood_scanner.cpp
  PUBLIC_DEPS monoscan::scan monoscan::selfsup monoscan::segment monoscan::classify monoscan::features monoscan::camera
  PRIVATE_DEPS TBB::tbb)
