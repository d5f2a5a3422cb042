// Loads a `surveil run --web` page in Debian's headless Chromium (software
// WebGL), waits for the Rerun viewer and for the run's stream, and takes two
// screenshots some seconds apart. Prints a JSON verdict; exits 1 when the
// viewer did not come up, the page made no stream connection, or the two
// screenshots are the same (nothing moved).
//
// With MODE `still` (a recording served by `surveil view`), the screenshots
// need not differ; the last must not be blank.
//
// node shot.mjs URL GRPC_PORT OUT_DIR [SETTLE_S] [moving|still]
import puppeteer from 'puppeteer-core';
import fs from 'node:fs';
import path from 'node:path';
import os from 'node:os';

const [url, grpcPort, outDir, settleArg, modeArg] = process.argv.slice(2);
const still = modeArg === 'still';
if (!url || !grpcPort || !outDir) {
  console.error('usage: node shot.mjs URL GRPC_PORT OUT_DIR [SETTLE_S]');
  process.exit(2);
}
const settle = Number(settleArg ?? 15) * 1000;
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
fs.mkdirSync(outDir, { recursive: true });

// The browser's profile: a directory of its own, removed when it closes.
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'surveil-chromium-'));
const browser = await puppeteer.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  userDataDir: profile,
  args: [
    '--headless=new', '--no-sandbox', '--disable-dev-shm-usage',
    // Software WebGL2; WebGPU off (the viewer crashes on it here).
    '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--enable-webgl', '--ignore-gpu-blocklist', '--window-size=1600,1000',
    // This machine's network is closed: no background traffic.
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--no-first-run', '--disable-quic',
  ],
  defaultViewport: { width: 1600, height: 1000 },
});
const verdict = { url, viewer: false, stream_responses: 0, stream_ok: false, shots: [], differ: false };
try {
  const page = await browser.newPage();
  page.on('response', (r) => {
    if (new URL(r.url()).port === String(grpcPort)) {
      verdict.stream_responses += 1;
      if (r.status() === 200) verdict.stream_ok = true;
    }
  });
  await page.goto(url, { waitUntil: 'domcontentloaded', timeout: 60000 });
  await page.waitForSelector('#the_canvas_id.visible', { timeout: 90000 });
  verdict.viewer = true;
  const deadline = Date.now() + 60000;
  while (!verdict.stream_ok && Date.now() < deadline) await sleep(500);
  await sleep(settle);
  for (const name of ['web-1.png', 'web-2.png']) {
    const file = path.join(outDir, name);
    await page.screenshot({ path: file });
    verdict.shots.push({ file, bytes: fs.statSync(file).size });
    await sleep(6000);
  }
  const [a, b] = verdict.shots.map((s) => fs.readFileSync(s.file));
  verdict.differ = !a.equals(b);
} finally {
  await browser.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
console.log(JSON.stringify(verdict));
// A blank 1600×1000 page compresses to a few kB; the viewer with data is far larger.
const drawn = verdict.shots.every((s) => s.bytes > 50000);
const ok = verdict.viewer && verdict.stream_ok && drawn && (still || verdict.differ);
process.exit(ok ? 0 : 1);
