monoscan_add_module(mapping
  SOURCES config.cpp grid_geometry.cpp log_odds_update.cpp reflection_map.cpp
          distance_transform.cpp scan_cut.cpp map_agreement.cpp
  PUBLIC_DEPS monoscan::core)
