#pragma once

// The plugin ABI: bumped whenever a change to libfovea's interface breaks binary compatibility
// with plugins (ModuleInfo layout, ModuleBase vtable, TypeOps, Blackboard, an exported function of
// libfovea removed or moved inline). The loader refuses plugins built against another value.
// 2: GridGeometry::cellOf became inline, when math was still inside libfovea.
// 3: ModuleInfo layout changed (typed handles bound through Dependency, no abiVersion field) and
// ModuleBase lost its slot table.
// fovea_math and fovea_net are not covered: they are static libraries that each plugin links into
// itself, so a change there needs a rebuild of the plugins that want it, never a bump.
// Overridable only so that the test suite can build a deliberately stale plugin.
#ifndef FOVEA_ABI_VERSION
#define FOVEA_ABI_VERSION 3
#endif

namespace fovea {
inline constexpr int kAbiVersion = FOVEA_ABI_VERSION;
}  // namespace fovea
