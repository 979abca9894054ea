# Built only with libtorch (MONOSCAN_WITH_TORCH), so in the Release suite only.
if(MONOSCAN_WITH_TORCH)
  monoscan_add_tests(autoencoder
    SOURCES network_test.cpp training_test.cpp model_folder_test.cpp)
endif()
