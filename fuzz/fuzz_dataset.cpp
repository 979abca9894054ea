// Dataset folders: dataset.yaml before a "---8<---" line, frames.csv after it (the files the
// table names do not exist unless the input names dataset.yaml or frames.csv itself).
#include "fuzz_util.hpp"
#include "io/dataset.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace monoscan;
    const auto [yaml, frames] = fuzz::split_input(data, size);
    fuzz::write_input("ds/dataset.yaml", yaml);
    const auto table = fuzz::write_input("ds/frames.csv", frames);
    fuzz::refuse_or_accept([&] { io::read_dataset(table.parent_path()); });
    return 0;
}
