// Per-column truth CSV of a dataset frame (for 64 columns).
#include "fuzz_util.hpp"
#include "io/dataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace monoscan;
    const auto path = fuzz::write_input("truth.csv", {reinterpret_cast<const char*>(data), size});
    fuzz::refuse_or_accept([&] { io::read_column_truth(path, 64); });
    return 0;
}
