# The convolutional autoencoder (Zeltner 3.2.2) on libtorch; built only with MONOSCAN_WITH_TORCH.
# libtorch stays private: the public header has no torch in it.
monoscan_add_module(autoencoder
  SOURCES network.cpp training.cpp model_folder.cpp
  PUBLIC_DEPS monoscan::cluster monoscan::core ${OpenCV_LIBS}
  PRIVATE_DEPS ${TORCH_LIBRARIES} yaml-cpp)
