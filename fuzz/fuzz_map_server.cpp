// map_server maps: the YAML before a "---8<---" line, the image (PGM or PNG) after it.
#include "fuzz_util.hpp"
#include "io/map_server.hpp"
#include "io/occupancy_map_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace monoscan;
    const auto [yaml, image] = fuzz::split_input(data, size);
    const auto path = fuzz::write_input("map.yaml", yaml);
    fuzz::write_input("map.pgm", image);
    fuzz::refuse_or_accept([&] { io::read_occupancy_map(path); });
    return 0;
}
