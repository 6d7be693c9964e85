// The match viewer's files, built into the program (Make/cmake/ViewerAssets.cmake): its page,
// style and scripts (Src/Evaluation/Viewer) and the plotting library they use (uPlot, from the
// npm package set-up installs), so that report.html can be written without the source tree.
#pragma once

#include <string_view>
#include <vector>

namespace tessera
{
struct ViewerAsset
{
  std::string_view name; // the file's name, e.g. "viewer.js"
  std::string_view text;
};

/** viewer.html, then the styles (*.css) and scripts (*.js) in the order the page takes them. */
const std::vector<ViewerAsset>& viewerAssets();
} // namespace tessera
