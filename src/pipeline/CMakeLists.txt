monoscan_add_module(pipeline
  SOURCES pixellaser.cpp scan_confidence.cpp illumination.cpp evaluation.cpp frame_truth.cpp patch_evaluation.cpp selfsup_online.cpp flood_scanner.cpp
  PUBLIC_DEPS monoscan::scan monoscan::selfsup monoscan::segment monoscan::classify monoscan::features monoscan::camera
  PRIVATE_DEPS TBB::tbb)
