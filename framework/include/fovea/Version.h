#pragma once

// Bumped whenever a change to the framework's headers breaks binary compatibility with plugins
// (ModuleInfo layout, ModuleBase vtable, TypeOps, an exported function removed or moved inline).
// 2: GridGeometry::cellOf became inline (plugins built against 1 import it from libfovea). The loader refuses plugins built against
// another value. Overridable only so that the test suite can build a deliberately stale plugin.
#ifndef FOVEA_ABI_VERSION
#define FOVEA_ABI_VERSION 2
#endif

namespace fovea {
inline constexpr int kAbiVersion = FOVEA_ABI_VERSION;
}  // namespace fovea
