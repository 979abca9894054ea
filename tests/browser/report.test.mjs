// `monoscan report` in a real browser: node report.test.mjs <report dir> <eval metrics.json>
// <screenshot.png>. Checks that the page loads with no console error and no failed request,
// that every number of the metrics table equals `monoscan eval --json`'s, that stepping frames
// (slider, arrow keys) changes the image shown, and takes a screenshot.
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, Check } from './browser.mjs';

const [reportDir, metricsFile, screenshot] = process.argv.slice(2);
const metrics = JSON.parse(fs.readFileSync(metricsFile, 'utf8'));
const check = new Check();
const browser = await launch();
try {
  const page = await browser.context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('requestfailed', (r) => errors.push('request failed: ' + r.url()));
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  await page.goto(pathToFileURL(path.join(reportDir, 'index.html')).href, { waitUntil: 'load' });

  check.ok(errors.length === 0, 'no console error: ' + JSON.stringify(errors));
  check.ok(requests.every((u) => u.startsWith('file:')), 'only local files are requested');

  // The metrics table: each row's data-value equals eval --json's value, and the number shown
  // is that value rounded as the row says.
  const rows = await page.$$eval('#metrics tr[data-key]', (trs) => trs.map((tr) => ({
    key: tr.dataset.key, value: tr.dataset.value, scale: Number(tr.dataset.scale),
    digits: Number(tr.dataset.digits), shown: tr.querySelector('td.ours').textContent,
  })));
  check.ok(rows.length >= 8, `the metrics table has ${rows.length} rows`);
  for (const r of rows) {
    const expected = metrics[r.key];
    check.ok(expected !== undefined, `eval --json has ${r.key}`);
    const value = r.value === 'null' ? null : Number(r.value);
    check.ok(value === expected, `${r.key}: report ${value} == eval ${expected}`);
    if (typeof expected === 'number') {
      const text = (expected * r.scale).toFixed(r.digits);
      check.ok(r.shown.split(' ')[0] === text, `${r.key}: shown "${r.shown}" starts "${text}"`);
    }
  }
  const histograms = await page.$$eval('svg.histogram rect.bar', (b) => b.length);
  check.ok(histograms > 0, `the histograms have ${histograms} bars`);

  // Stepping frames: the slider and the arrow keys change the frame and its image.
  const state = () => page.evaluate(() => {
    const visible = document.querySelector('#viewer .frame:not([hidden])');
    return { frame: document.getElementById('viewer').dataset.frame,
             image: visible.querySelector('svg.overlay image').getAttribute('href'),
             label: document.getElementById('frame-label').textContent };
  });
  const frames = await page.$$eval('#viewer .frame', (f) => f.length);
  check.ok(frames >= 2, `the viewer has ${frames} frames`);
  const first = await state();
  await page.focus('#slider');
  await page.keyboard.press('ArrowRight');
  const second = await state();
  check.ok(second.frame !== first.frame && second.image !== first.image,
           `ArrowRight: frame ${first.frame} -> ${second.frame}, image ${first.image} -> ${second.image}`);
  check.ok(second.label.includes('frame ' + second.frame), 'the label names the frame: ' + second.label);
  await page.keyboard.press('ArrowLeft');
  check.ok((await state()).frame === first.frame, 'ArrowLeft steps back');
  await page.$eval('#slider', (s) => { s.value = s.max; s.dispatchEvent(new Event('input')); });
  const last = await state();
  check.ok(last.frame !== first.frame, `slider to the end: frame ${last.frame}`);
  const drawn = await page.evaluate(() => {
    const img = document.querySelector('#viewer .frame:not([hidden]) svg.overlay image');
    const r = img.getBoundingClientRect();
    return r.width > 50 && r.height > 50;
  });
  check.ok(drawn, 'the frame image is laid out');

  await page.$eval('#slider', (s) => { s.value = '0'; s.dispatchEvent(new Event('input')); });
  fs.mkdirSync(path.dirname(screenshot), { recursive: true });
  await page.screenshot({ path: screenshot, fullPage: true });
  check.ok(fs.statSync(screenshot).size > 10000, 'screenshot written: ' + screenshot);
  check.ok(errors.length === 0, 'still no console error: ' + JSON.stringify(errors));
} finally {
  await browser.close();
}
check.done();
