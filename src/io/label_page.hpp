#pragma once
// The page of `monoscan label`: one HTML document (style and script inline) that shows an
// image and paints its traversability mask over it (floor 255, obstacle 0, unknown 128, the
// dataset convention of docs/dataset-format.md) with a brush, a flood fill of similar colour
// (from the clicked pixel, over 4-neighbours whose colour is within a tolerance of the seed's),
// undo and zoom, and saves it to the server that served it.
//
// The page talks to these routes, each with `?token=<token>`: GET /api/images (JSON list of
// {name, width, height, labelled}), GET /api/image/<name> (PNG), GET /api/mask/<name> (raw
// bytes, one label per pixel, row-major; 204 when none yet), PUT /api/mask/<name> (the same),
// GET /api/suggest/<name> (the same bytes: a first mask to correct; X-Suggestion names how).
//
// Hooks for tests: buttons #tool-brush, #tool-fill, #label-floor, #label-obstacle,
// #label-unknown, #suggest, #undo, #zoom-in, #zoom-out, #save; the canvas #paint (image pixels,
// CSS size = pixels x zoom); #status says what happened; body[data-image] names the image shown,
// body[data-suggested] the last one a suggestion was applied to.

#include <string>

namespace monoscan::io {

/// The page. `token` is written into it so that its requests carry it.
std::string label_page_html(const std::string& token);

}  // namespace monoscan::io
