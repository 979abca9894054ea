// `monoscan label` in a real browser: node label.test.mjs <monoscan binary> <work folder>.
// Makes two small images (a red wall above a grey floor with a black box on it) and a camera
// file, starts `monoscan label` on them, checks the server's refusals (no token, a wrong one,
// a path outside the images being labelled, an oversized and a wrong-sized upload), then in the page fills
// the floor, paints an obstacle stroke while zoomed in, undoes a stroke, saves, and finds the
// mask on disk with the expected pixels and the dataset written beside it; asks for the
// flood-fill suggestion on the second image and undoes it.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { launch, Check } from './browser.mjs';

const [bin, work] = process.argv.slice(2);
const W = 160, H = 120;
fs.rmSync(work, { recursive: true, force: true });
fs.mkdirSync(path.join(work, 'images'), { recursive: true });

// Red wall (rows < 60), grey floor, a black box at x 70..89, y 85..104 (binary PPM).
function writeImage(file, shift) {
  const px = Buffer.alloc(W * H * 3);
  for (let y = 0; y < H; ++y)
    for (let x = 0; x < W; ++x) {
      const box = x >= 70 + shift && x < 90 + shift && y >= 85 && y < 105;
      const c = box ? [0, 0, 0] : y < 60 ? [200, 40, 40] : [120, 120, 120];
      px.set(c, 3 * (y * W + x));
    }
  fs.writeFileSync(file, Buffer.concat([Buffer.from(`P6\n${W} ${H}\n255\n`), px]));
}
writeImage(path.join(work, 'images', 'a.ppm'), 0);
writeImage(path.join(work, 'images', 'b.ppm'), 20);
const camera = path.join(work, 'camera.yaml');
fs.writeFileSync(camera, `%YAML:1.0\n---\nimage_width: ${W}\nimage_height: ${H}\n` +
  'camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n' +
  '   data: [ 150., 0., 80., 0., 150., 60., 0., 0., 1. ]\n' +
  'mount_height_m: 0.5\nmount_pitch_deg: 30\n');

// An 8-bit greyscale PNG as written by OpenCV: inflate the IDAT chunks, undo the row filters.
function readGreyPng(file) {
  const b = fs.readFileSync(file);
  let at = 8, width = 0, height = 0;
  const idat = [];
  while (at < b.length) {
    const len = b.readUInt32BE(at), type = b.toString('ascii', at + 4, at + 8);
    const data = b.subarray(at + 8, at + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0); height = data.readUInt32BE(4);
      if (data[8] !== 8 || data[9] !== 0) throw new Error('not an 8-bit grey PNG');
    } else if (type === 'IDAT') idat.push(data);
    at += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const out = new Uint8Array(width * height);
  for (let y = 0; y < height; ++y) {
    const f = raw[y * (width + 1)], row = raw.subarray(y * (width + 1) + 1, (y + 1) * (width + 1));
    for (let x = 0; x < width; ++x) {
      const a = x ? out[y * width + x - 1] : 0, up = y ? out[(y - 1) * width + x] : 0;
      const c = x && y ? out[(y - 1) * width + x - 1] : 0;
      const p = a + up - c, pa = Math.abs(p - a), pb = Math.abs(p - up), pc = Math.abs(p - c);
      const pred = [0, a, up, (a + up) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? up : c][f];
      out[y * width + x] = (row[x] + pred) & 255;
    }
  }
  return { width, height, at: (x, y) => out[y * width + x] };
}

const check = new Check();
const out = path.join(work, 'out');
const server = spawn(bin, ['-q', 'label', '--images', path.join(work, 'images', '*.ppm'),
  '--out', out, '--camera', camera], { stdio: ['ignore', 'pipe', 'inherit'] });
const exited = new Promise((resolve) => server.on('exit', (code) => resolve(code)));
const url = await new Promise((resolve, reject) => {
  let text = '';
  server.stdout.on('data', (d) => {
    text += d;
    const m = text.match(/open (http:\/\/127\.0\.0\.1:\d+\/\?token=([0-9a-f]+))/);
    if (m) resolve(m[1]);
  });
  server.on('exit', (code) => reject(new Error('monoscan label exited with ' + code)));
  setTimeout(() => reject(new Error('no URL printed in 20 s')), 20000);
});
const base = url.slice(0, url.indexOf('/?'));
const token = url.slice(url.indexOf('token=') + 6);
check.ok(/^[0-9a-f]{32}$/.test(token), 'a 128-bit token in the URL');

let browser;
try {
  // Refusals.
  check.ok((await fetch(base + '/')).status === 403, 'no token: 403');
  check.ok((await fetch(base + '/api/images?token=' + '0'.repeat(32))).status === 403,
           'a wrong token: 403');
  check.ok((await fetch(`${base}/api/image/..%2Fcamera.yaml?token=${token}`)).status === 404,
           'a path outside the images being labelled (../camera.yaml): 404');
  check.ok((await fetch(`${base}/api/image/%2E%2E%2F%2E%2E%2Fetc%2Fpasswd?token=${token}`)).status === 404,
           'an encoded ../../etc/passwd: 404');
  const put = (name, bytes, t = token) => fetch(`${base}/api/mask/${name}?token=${t}`,
    { method: 'PUT', body: bytes, headers: { 'Content-Type': 'application/octet-stream' } });
  check.ok((await put('a.ppm', new Uint8Array(W * H + 4096).fill(255))).status === 413,
           'an oversized upload: 413');
  check.ok((await put('a.ppm', new Uint8Array(W * H - 1).fill(255))).status === 400,
           'a mask of the wrong size: 400');
  check.ok((await put('a.ppm', new Uint8Array(W * H).fill(7))).status === 400,
           'a mask with a value not 0/128/255: 400');
  check.ok((await put('a.ppm', new Uint8Array(W * H).fill(255), 'f'.repeat(32))).status === 403,
           'an upload with a wrong token: 403');
  check.ok(!fs.existsSync(path.join(out, 'masks', 'a.png')), 'no mask written by the refusals');

  // The page: fill the floor, zoom in, paint an obstacle stroke, undo a stroke, save.
  browser = await launch();
  const page = await browser.context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(url);
  await page.waitForSelector('body[data-ready="1"]', { timeout: 15000 });
  check.ok((await page.getAttribute('body', 'data-image')) === 'a.ppm', 'the first image is shown');
  const pixel = async (x, y) => {  // page coordinates of an image pixel's centre
    const r = await page.$eval('#paint', (c) => { const b = c.getBoundingClientRect();
      return { left: b.left, top: b.top, zoom: b.width / c.width }; });
    return { x: r.left + (x + 0.5) * r.zoom, y: r.top + (y + 0.5) * r.zoom };
  };
  await page.click('#tool-fill');
  await page.click('#label-floor');
  let p = await pixel(20, 100);
  await page.mouse.click(p.x, p.y);

  await page.click('#zoom-in');
  const cssWidth = await page.$eval('#paint', (c) => c.getBoundingClientRect().width);
  check.ok(Math.abs(cssWidth - 1.5 * W) < 1, `zoom in: the canvas is ${cssWidth} px wide`);
  await page.click('#tool-brush');
  await page.click('#label-obstacle');
  await page.$eval('#size', (s) => { s.value = '6'; });
  p = await pixel(5, 30);
  const q = await pixel(154, 30);
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  await page.mouse.move(q.x, q.y, { steps: 12 });
  await page.mouse.up();

  await page.click('#label-floor');  // a stroke then undone: must not reach the file
  p = await pixel(5, 10);
  await page.mouse.move(p.x, p.y);
  await page.mouse.down();
  await page.mouse.move(p.x + 200, p.y, { steps: 8 });
  await page.mouse.up();
  const before = await page.evaluate(() => mask[10 * w + 60]);
  await page.click('#undo');
  const after = await page.evaluate(() => mask[10 * w + 60]);
  check.ok(before === 255 && after === 128, `undo: pixel (60, 10) ${before} -> ${after}`);

  await page.click('#save');
  await page.waitForSelector('body[data-image="b.ppm"]', { timeout: 15000 });
  check.ok((await page.getAttribute('body', 'data-saved')) === 'a.ppm',
           'saved a.ppm, and the next image (b.ppm) is shown');

  // The suggestion (flood-fill floor: the camera is given) on b.ppm, then undone.
  await page.click('#suggest');
  await page.waitForSelector('body[data-suggested="b.ppm"]', { timeout: 15000 });
  const suggested = await page.evaluate(() => [mask[110 * w + 20], mask[20 * w + 20]]);
  check.ok(suggested[0] === 255 && suggested[1] === 0,
           `suggest: floor (20, 110) = ${suggested[0]}, wall (20, 20) = ${suggested[1]}`);
  await page.click('#undo');
  check.ok((await page.evaluate(() => mask[110 * w + 20])) === 128, 'undo takes the suggestion back');
  check.ok((await fetch(`${base}/api/suggest/..%2Fcamera.yaml?token=${token}`)).status === 404,
           'a suggestion for a path outside the images: 404');
  check.ok(errors.length === 0, 'no console error: ' + JSON.stringify(errors));

  // The mask on disk.
  const m = readGreyPng(path.join(out, 'masks', 'a.png'));
  check.ok(m.width === W && m.height === H, `mask ${m.width}x${m.height}`);
  const expect = [[20, 100, 255, 'filled floor'], [150, 70, 255, 'filled floor, far side'],
    [80, 95, 128, 'the box: the fill stops at its edge'], [80, 30, 0, 'the obstacle stroke'],
    [150, 31, 0, 'the stroke near its end'], [80, 45, 128, 'the wall off the stroke'],
    [60, 10, 128, 'the undone stroke']];
  for (const [x, y, v, what] of expect)
    check.ok(m.at(x, y) === v, `mask (${x}, ${y}) = ${m.at(x, y)}, expected ${v}: ${what}`);
  let others = 0;
  for (let y = 0; y < H; ++y) for (let x = 0; x < W; ++x)
    if (![0, 128, 255].includes(m.at(x, y))) ++others;
  check.ok(others === 0, 'every mask pixel is 0, 128 or 255');
  const frames = fs.readFileSync(path.join(out, 'dataset', 'frames.csv'), 'utf8').trim().split('\n');
  check.ok(frames.length === 2 && frames[1].includes('masks/'),
           'the dataset holds the labelled frame with its mask: ' + frames[1]);
  check.ok(fs.existsSync(path.join(out, 'dataset', 'dataset.yaml')), 'dataset.yaml written');

  const quit = await fetch(`${base}/api/quit?token=${token}`, { method: 'POST' });
  check.ok(quit.status === 200, 'quit: 200');
  check.ok((await exited) === 0, 'monoscan label exits 0 after quit');
} finally {
  if (browser) await browser.close();
  if (server.exitCode === null) server.kill();
}
check.done();
