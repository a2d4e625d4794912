#pragma once

#include <string>
#include <string_view>

namespace uavsim::sim {

// The 3D viewer's JavaScript (three.js and tools/viewer/src/viewer.js, bundled and
// minified; see tools/viewer/README.md), compiled into the program.
std::string_view viewerBundle();

// The 3D view of a report: a <section> with the canvas, the time slider (disabled when the
// scene has no animation), a place for a checkbox per group, and a note shown where scripts
// are off, and the view's size (scene and viewer, in kB); then the scene (binary glTF, base64) and
// the viewer's script. Hidden until the script runs, so a page without scripts reads as the 2D
// report. `title` is escaped; the scene reaches the page as base64 only, so no name in it can close
// the script element.
std::string viewerSection(const std::string& title, const std::string& glb, bool with_time_slider);

// The bytes as base64 (RFC 4648, with padding).
std::string base64(const std::string& bytes);

}  // namespace uavsim::sim
