// CARMEN logs, plain and gzip (zlib reads plain files as they are): read_carmen and the
// spatial commands' read_carmen_sequence.
#include "fuzz_util.hpp"
#include "io/carmen.hpp"
#include "io/scan_sequence.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace monoscan;
    const auto path = fuzz::write_input("log.clog", {reinterpret_cast<const char*>(data), size});
    fuzz::refuse_or_accept([&] { io::read_carmen(path); });
    fuzz::refuse_or_accept([&] { io::read_carmen_sequence(path, 0.0); });
    return 0;
}
