#include "sim/report/viewer_html.h"

#include "sim/report/report_html.h"

namespace uavsim::sim {
namespace {

constexpr const char* kViewerCss =
    ".view3d canvas{display:block;width:100%;max-width:1200px;height:auto;border:1px solid #ccc}"
    ".view3d-controls{display:flex;gap:12px;align-items:center;flex-wrap:wrap;margin:6px 0}"
    ".view3d-time{flex:1;min-width:300px}.view3d-toggles "
    "label{margin-right:10px;white-space:nowrap}";

std::string sectionMarkup(const std::string& title, bool with_time_slider,
                          std::size_t scene_bytes) {
  std::string h = "<section id='view3d' class='view3d' hidden><style>";
  h += kViewerCss;
  h += "</style><h2>" + htmlEscape(title) +
       "</h2><p class='view3d-message'>Drag to turn, scroll to zoom, right-drag to pan.</p>"
       "<canvas id='view3d-canvas' width='1200' height='640'></canvas>"
       "<div class='view3d-controls'>";
  if (with_time_slider) {
    h += "<button type='button' class='view3d-play'>play</button>"
         "<input type='range' class='view3d-time' min='0' max='1000' value='0' "
         "aria-label='time'><span class='view3d-time-label'></span>";
  } else {
    h += "<input type='range' class='view3d-time' hidden disabled><span "
         "class='view3d-time-label' hidden></span>";
  }
  const auto kb = [](std::size_t bytes) { return std::to_string((bytes + 512) / 1024) + " kB"; };
  h += "</div><div class='view3d-toggles'></div><p class='view3d-info'></p><p class='view3d-size'>"
       "Size of this view: scene " +
       kb(scene_bytes) + " (base64), viewer " + kb(viewerBundle().size()) +
       " (three.js and the viewer, minified).</p></section>"
       "<noscript><p>The 3D view needs JavaScript; scene.glb opens in any glTF viewer.</p>"
       "</noscript>";
  return h;
}

}  // namespace

std::string base64(const std::string& bytes) {
  static const char* const kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4 + bytes.size() / 57 + 1);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const auto at = [&](std::size_t k) {
      return k < bytes.size() ? static_cast<unsigned>(static_cast<unsigned char>(bytes[k])) : 0u;
    };
    const unsigned v = at(i) << 16 | at(i + 1) << 8 | at(i + 2);
    out += kAlphabet[v >> 18 & 63];
    out += kAlphabet[v >> 12 & 63];
    out += i + 1 < bytes.size() ? kAlphabet[v >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

std::string viewerSection(const std::string& title, const std::string& glb, bool with_time_slider) {
  const std::string scene = base64(glb);
  std::string h = sectionMarkup(title, with_time_slider, scene.size());
  h += "<script type='application/octet-stream' id='view3d-scene'>";
  h += scene;
  h += "</script><script id='view3d-bundle'>";
  // The bundle is minified JavaScript; "</script" cannot occur in it (checked by a test).
  h += viewerBundle();
  h += "</script>";
  return h;
}

}  // namespace uavsim::sim
