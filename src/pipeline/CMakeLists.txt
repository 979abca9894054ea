monoscan_add_module(pipeline
  SOURCES pixellaser.cpp pixellaser_training.cpp raw_offset.cpp feature_study.cpp scan_confidence.cpp motion_agreement.cpp illumination.cpp evaluation.cpp frame_truth.cpp patch_evaluation.cpp selfsup_online.cpp flood_scanner.cpp selfsup_scanner.cpp birdseye_grid.cpp
  PUBLIC_DEPS monoscan::scan monoscan::selfsup monoscan::segment monoscan::classify monoscan::features monoscan::camera monoscan::mapping monoscan::planning
  PRIVATE_DEPS TBB::tbb)
