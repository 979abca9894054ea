#include "io/label_page.hpp"

#include "io/svg_plot.hpp"

namespace monoscan::io {
namespace {

const char* const kLabelHead = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>monoscan label</title><style>
body { font: 14px system-ui, sans-serif; margin: 0; display: flex; flex-direction: column; height: 100vh; }
#bar { display: flex; gap: 6px; align-items: center; padding: 6px 10px; background: #f0f0f0; flex-wrap: wrap; }
#bar button { padding: 4px 10px; } #bar button.on { background: #2f6eb4; color: #fff; }
#wrap { flex: 1; overflow: auto; background: #555; }
#stack { position: relative; display: inline-block; margin: 10px; }
#stack canvas { position: absolute; left: 0; top: 0; image-rendering: pixelated; }
#paint { cursor: crosshair; } #status { margin-left: 12px; color: #333; }
</style></head><body>
<div id="bar">
 <button id="tool-brush" class="on">brush (b)</button><button id="tool-fill">fill (f)</button><button id="suggest">suggest (g)</button>
 size <input id="size" type="range" min="1" max="60" value="12">
 tolerance <input id="tolerance" type="range" min="0" max="120" value="30">
 | <button id="label-floor" class="on">floor (1)</button><button id="label-obstacle">obstacle (2)</button>
 <button id="label-unknown">unknown (3)</button>
 | <button id="undo">undo (ctrl+z)</button><button id="zoom-out">-</button><button id="zoom-in">+</button>
 | <button id="save">save, next (s)</button><span id="status"></span>
</div>
<div id="wrap"><div id="stack"><canvas id="photo"></canvas><canvas id="paint"></canvas></div></div>
<script>
)";

// The labels as the dataset stores them, and how they are tinted over the image.
const char* const kLabelScript = R"(
const LABEL = { floor: 255, obstacle: 0, unknown: 128 };
const TINT = { 255: [0, 200, 0, 110], 0: [230, 0, 0, 120], 128: [0, 0, 0, 0] };
const q = (u) => u + (u.includes('?') ? '&' : '?') + 'token=' + encodeURIComponent(TOKEN);
const $ = (id) => document.getElementById(id);
const photo = $('photo'), paint = $('paint');
let images = [], index = 0, w = 0, h = 0, pixels = null, mask = null, zoom = 1;
let tool = 'brush', label = 255, undo = [], drawing = false, last = null;

function status(t) { $('status').textContent = t; }
function pick(group, id) {
  document.querySelectorAll(group).forEach((b) => b.classList.toggle('on', b.id === id));
}
function setTool(t) { tool = t; pick('[id^=tool-]', 'tool-' + t); }
function setLabel(name) { label = LABEL[name]; pick('[id^=label-]', 'label-' + name); }
function setZoom(z) {
  zoom = Math.max(0.25, Math.min(8, z));
  for (const c of [photo, paint]) { c.style.width = w * zoom + 'px'; c.style.height = h * zoom + 'px'; }
  $('stack').style.width = w * zoom + 'px'; $('stack').style.height = h * zoom + 'px';
}
function redraw() {
  const ctx = paint.getContext('2d');
  const out = ctx.createImageData(w, h);
  for (let i = 0; i < w * h; ++i) out.data.set(TINT[mask[i]], 4 * i);
  ctx.putImageData(out, 0, 0);
}
function pushUndo() { undo.push(mask.slice()); if (undo.length > 50) undo.shift(); }
function dab(x, y) {
  const r = Number($('size').value) / 2, r2 = r * r;
  for (let yy = Math.floor(y - r); yy <= y + r; ++yy)
    for (let xx = Math.floor(x - r); xx <= x + r; ++xx)
      if (xx >= 0 && yy >= 0 && xx < w && yy < h && (xx - x) ** 2 + (yy - y) ** 2 <= r2)
        mask[yy * w + xx] = label;
}
function stroke(a, b) {  // dabs every half pixel along the segment
  const n = Math.max(1, Math.ceil(2 * Math.hypot(b.x - a.x, b.y - a.y)));
  for (let k = 0; k <= n; ++k) dab(a.x + (b.x - a.x) * k / n, a.y + (b.y - a.y) * k / n);
}
// Flood fill from the seed over 4-neighbours whose colour is within the tolerance (max over
// R, G, B) of the seed's colour.
function fill(x, y) {
  const tol = Number($('tolerance').value), seen = new Uint8Array(w * h);
  const s = 4 * (y * w + x), sr = pixels[s], sg = pixels[s + 1], sb = pixels[s + 2];
  const stack = [y * w + x]; seen[y * w + x] = 1;
  while (stack.length) {
    const p = stack.pop(), px = p % w, py = (p - px) / w;
    mask[p] = label;
    for (const [nx, ny] of [[px + 1, py], [px - 1, py], [px, py + 1], [px, py - 1]]) {
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const n = ny * w + nx;
      if (seen[n]) continue;
      const c = 4 * n;
      if (Math.max(Math.abs(pixels[c] - sr), Math.abs(pixels[c + 1] - sg), Math.abs(pixels[c + 2] - sb)) > tol) continue;
      seen[n] = 1; stack.push(n);
    }
  }
}
function at(e) {
  const r = paint.getBoundingClientRect();
  return { x: (e.clientX - r.left) / zoom, y: (e.clientY - r.top) / zoom };
}
paint.addEventListener('pointerdown', (e) => {
  if (!mask) return;
  const p = at(e);
  pushUndo();
  if (tool === 'fill') {
    const x = Math.floor(p.x), y = Math.floor(p.y);
    if (x >= 0 && y >= 0 && x < w && y < h) fill(x, y);
  } else { drawing = true; last = p; dab(p.x, p.y); paint.setPointerCapture(e.pointerId); }
  redraw();
});
paint.addEventListener('pointermove', (e) => {
  if (!drawing) return;
  const p = at(e); stroke(last, p); last = p; redraw();
});
paint.addEventListener('pointerup', () => { drawing = false; });
$('tool-brush').onclick = () => setTool('brush');
$('tool-fill').onclick = () => setTool('fill');
for (const name of Object.keys(LABEL)) $('label-' + name).onclick = () => setLabel(name);
$('undo').onclick = () => { if (undo.length) { mask = undo.pop(); redraw(); status('undone'); } };
$('zoom-in').onclick = () => setZoom(zoom * 1.5);
$('zoom-out').onclick = () => setZoom(zoom / 1.5);
$('save').onclick = save;
// The server's first guess (flood-fill floor, or the model's boundary) replaces the mask; undo
// brings the painted one back.
async function suggest() {
  if (!mask) return;
  const name = images[index].name;
  const r = await fetch(q('/api/suggest/' + encodeURIComponent(name)));
  if (!r.ok) { status('no suggestion: ' + (await r.text())); return; }
  const b = new Uint8Array(await r.arrayBuffer());
  if (b.length !== w * h) { status('no suggestion: it has the wrong size'); return; }
  pushUndo(); mask = b; redraw();
  document.body.dataset.suggested = name;
  status('suggested by ' + r.headers.get('X-Suggestion') + ': correct it, then save');
}
$('suggest').onclick = suggest;
$('wrap').addEventListener('wheel', (e) => {
  if (e.ctrlKey) { e.preventDefault(); setZoom(zoom * (e.deltaY < 0 ? 1.25 : 0.8)); }
}, { passive: false });
document.addEventListener('keydown', (e) => {
  if (e.ctrlKey && e.key === 'z') { $('undo').click(); e.preventDefault(); return; }
  const act = { b: () => setTool('brush'), f: () => setTool('fill'), 1: () => setLabel('floor'),
    2: () => setLabel('obstacle'), 3: () => setLabel('unknown'), s: save, g: suggest,
    '+': () => setZoom(zoom * 1.5), '-': () => setZoom(zoom / 1.5) }[e.key];
  if (act) { act(); e.preventDefault(); }
});

async function save() {
  if (!mask) return;
  const name = images[index].name;
  status('saving ' + name + ' ...');
  const r = await fetch(q('/api/mask/' + encodeURIComponent(name)), { method: 'PUT',
    headers: { 'Content-Type': 'application/octet-stream' }, body: mask });
  if (!r.ok) { status('not saved: ' + r.status + ' ' + (await r.text())); return; }
  images[index].labelled = true;
  document.body.dataset.saved = name;
  status('saved ' + name + ': ' + (await r.text()));
  const next = images.findIndex((im, k) => k > index && !im.labelled);
  if (next >= 0) await load(next);
  else status('saved ' + name + '; every image is labelled');
}
async function load(k) {
  index = k;
  const im = images[k];
  const img = new Image();
  img.src = q('/api/image/' + encodeURIComponent(im.name));
  await img.decode();
  w = img.naturalWidth; h = img.naturalHeight;
  for (const c of [photo, paint]) { c.width = w; c.height = h; }
  const ctx = photo.getContext('2d');
  ctx.drawImage(img, 0, 0);
  pixels = ctx.getImageData(0, 0, w, h).data;
  mask = new Uint8Array(w * h).fill(128);
  const m = await fetch(q('/api/mask/' + encodeURIComponent(im.name)));
  if (m.status === 200) { const b = new Uint8Array(await m.arrayBuffer()); if (b.length === w * h) mask = b; }
  undo = [];
  setZoom(zoom); redraw();
  document.body.dataset.image = im.name;
  document.title = 'monoscan label: ' + im.name;
  status((k + 1) + ' of ' + images.length + ': ' + im.name + (m.status === 200 ? ' (its saved mask)' : ''));
}
(async () => {
  const r = await fetch(q('/api/images'));
  images = await r.json();
  const first = images.findIndex((im) => !im.labelled);
  await load(first >= 0 ? first : 0);
  document.body.dataset.ready = '1';
})();
</script></body></html>
)";

}  // namespace

std::string label_page_html(const std::string& token) {
    // The token is hex (cmd_label makes it), but escape it anyway: it goes into a script.
    return std::string(kLabelHead) + "const TOKEN = '" + xml_escape(token) + "';\n" + kLabelScript;
}

}  // namespace monoscan::io
