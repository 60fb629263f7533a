// Where the CLI reaches the libcamera adapter: the module uno_libcamera.so
// (libcamera_plugin.hpp), opened on the first call and kept for the life of
// the process. It is looked up next to the executable, at the path from the
// install's bin directory to its lib/uno directory (the build tree mirrors
// it), so the build tree and an installed package each find their own.
// Needs no libcamera header and links no libcamera: a run that opens no
// libcamera camera never maps it.
#pragma once

#include "libcamera/libcamera_plugin.hpp"
#include "uno/result.hpp"

namespace uno::platform {

// The module's table, or a runtime error (kRuntime, 4) naming the path
// and dlopen's reason (module missing, libcamera's shared library missing,
// an executable that does not export uno's symbols) or the ABI mismatch.
// The result of the first call is kept: later calls repeat it.
Result<const LibcameraPlugin*> libcamera_plugin();

}  // namespace uno::platform
