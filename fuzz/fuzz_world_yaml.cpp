// World files of the simulator.
#include "fuzz_util.hpp"
#include "io/world_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace monoscan;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    fuzz::refuse_or_accept([&] { io::parse_world(text, "world.yaml"); });
    return 0;
}
