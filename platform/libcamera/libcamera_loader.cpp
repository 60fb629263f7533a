#include "libcamera/libcamera_loader.hpp"

#include <unistd.h>

#include <array>
#include <string>

#include <dlfcn.h>

namespace uno::platform {
namespace {

// The executable's directory, from the kernel's link (argv[0] may be relative or absent).
std::string executable_dir() {
  std::array<char, 4096> path{};
  const ssize_t n = ::readlink("/proc/self/exe", path.data(), path.size() - 1);
  if (n <= 0) return ".";
  const std::string exe(path.data(), static_cast<std::size_t>(n));
  const auto slash = exe.rfind('/');
  return slash == std::string::npos ? "." : exe.substr(0, slash);
}

Result<const LibcameraPlugin*> load() {
  const std::string path = executable_dir() + "/" + UNO_LIBCAMERA_PLUGIN_RELPATH;
  // RTLD_NOW: a symbol the executable does not provide fails here, with its
  // name, not at the first call. Never dlclose'd: the sources it opens live in it.
  void* module = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (module == nullptr) return runtime_error("cannot load the libcamera adapter: " + std::string(::dlerror()));
  using Entry = const LibcameraPlugin* (*)();
  auto entry = reinterpret_cast<Entry>(::dlsym(module, kLibcameraPluginEntry));
  if (entry == nullptr) return runtime_error("the libcamera adapter " + path + " exports no " + kLibcameraPluginEntry);
  const LibcameraPlugin* plugin = entry();
  if (plugin == nullptr || plugin->abi != kLibcameraPluginAbi) {
    return runtime_error("the libcamera adapter " + path + " is from another version of uno (interface " +
                         std::to_string(plugin == nullptr ? 0 : plugin->abi) + ", this uno has " +
                         std::to_string(kLibcameraPluginAbi) + ")");
  }
  return plugin;
}

}  // namespace

Result<const LibcameraPlugin*> libcamera_plugin() {
  static const Result<const LibcameraPlugin*> plugin = load();  // thread-safe once
  return plugin;
}

}  // namespace uno::platform
