#pragma once

// Bumped whenever a change to the framework's headers breaks binary compatibility with plugins
// (ModuleInfo layout, ModuleBase vtable, TypeOps, an exported function removed or moved inline).
// 2: GridGeometry::cellOf became inline (plugins built against 1 import it from libfovea).
// 3: ModuleInfo layout changed (typed handles bound through Dependency, no abiVersion field) and
// ModuleBase lost its slot table. The loader refuses plugins built against another value.
// Overridable only so that the test suite can build a deliberately stale plugin.
#ifndef FOVEA_ABI_VERSION
#define FOVEA_ABI_VERSION 3
#endif

namespace fovea {
inline constexpr int kAbiVersion = FOVEA_ABI_VERSION;
}  // namespace fovea
