#pragma once

namespace uavsim {

// The uavsim version (CMake's project version) and the git commit the build was made from
// (`git describe --always --dirty`: a hash, "-dirty" when the tree had changes; "unknown"
// outside a git checkout). Every output records both, so a result can be traced to its build.
const char* version();
const char* gitCommit();

// The version of the summary.json layout: raised when a key is added, changes meaning or goes
// away. 2: `geo` and `sortie` (worlds from OpenStreetMap, inspect_line stretches).
inline constexpr int kSummarySchemaVersion = 2;

}  // namespace uavsim
