monoscan_add_module(pipeline
  SOURCES pixellaser.cpp evaluation.cpp frame_truth.cpp patch_evaluation.cpp
  PUBLIC_DEPS monoscan::scan monoscan::classify monoscan::camera monoscan::mapping monoscan::localization monoscan::planning monoscan::sim
  PRIVATE_DEPS TBB::tbb)
