// The system's Chromium (Debian's `chromium`) started headless through playwright-core, with
// a fresh profile and nothing that reaches the network; shared by the browser tests.
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

export const chromiumPath = process.env.MONOSCAN_CHROMIUM || '/usr/bin/chromium';

export async function launch() {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'monoscan-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: chromiumPath,
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    viewport: { width: 1280, height: 900 },
  });
  return {
    context,
    async close() {
      await context.close();
      fs.rmSync(profile, { recursive: true, force: true });
    },
  };
}

// A failed check: prints what was expected and exits 1 after closing the browser.
export class Check {
  constructor() { this.failures = []; }
  ok(condition, what) {
    if (!condition) this.failures.push(what);
    console.log(`${condition ? 'ok  ' : 'FAIL'} ${what}`);
  }
  done() {
    if (this.failures.length) {
      console.error(`${this.failures.length} check(s) failed`);
      process.exit(1);
    }
  }
}
