// scans.jsonl written by `monoscan scan`.
#include "fuzz_util.hpp"
#include "io/scans_jsonl.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace monoscan;
    const auto path = fuzz::write_input("scans.jsonl", {reinterpret_cast<const char*>(data), size});
    fuzz::refuse_or_accept([&] { io::read_scans_jsonl(path); });
    return 0;
}
