#include <dlfcn.h>

#include <string>
#include <system_error>

#include "autoencoder_module.hpp"
#include "core/error.hpp"

namespace monoscan::cli {
namespace {

namespace fs = std::filesystem;

const AutoencoderModuleApi* open_autoencoder_module() {
    std::error_code ec;
    const fs::path self = fs::read_symlink("/proc/self/exe", ec);
    const fs::path path = (ec ? fs::path{} : self.parent_path()) / "monoscan_autoencoder.so";
    if (!fs::exists(path)) return nullptr;  // built without libtorch
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* why = dlerror();
        throw Error(
            path.string(), 0,
            std::string("the autoencoder (libtorch) cannot be loaded: ") + (why ? why : "unknown"));
    }
    using Entry = const AutoencoderModuleApi* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(handle, kAutoencoderModuleSymbol));
    const AutoencoderModuleApi* table = entry ? entry() : nullptr;
    if (!table || table->version != AutoencoderModuleApi::kVersion)
        throw Error(path.string(), 0, "is not the autoencoder module of this monoscan build");
    return table;
}

}  // namespace

const AutoencoderModuleApi* autoencoder_module() {
    // Loaded once and kept: unloading libtorch at exit gains nothing.
    static const AutoencoderModuleApi* const api = open_autoencoder_module();
    return api;
}

}  // namespace monoscan::cli
