monoscan_add_module(selfsup
  SOURCES ground_labels.cpp image_labels.cpp retrain_trigger.cpp
  PUBLIC_DEPS monoscan::camera monoscan::features)
