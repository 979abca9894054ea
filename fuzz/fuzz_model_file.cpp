// Model files written by `monoscan train`.
#include "fuzz_util.hpp"
#include "io/model_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace monoscan;
    const auto path = fuzz::write_input("model.yaml", {reinterpret_cast<const char*>(data), size});
    fuzz::refuse_or_accept([&] { io::read_model_file(path); });
    return 0;
}
