#!/usr/bin/env node
// Measures a viewer page in headless Chromium: time until it is ready, and the time per animation frame
// while it plays at 16x (docs/view.md, docs/performance.md). Not a test: it prints figures.
// usage: node test/view/browser/measure.mjs PAGE.html [SECONDS]
import fs from 'node:fs';
import path from 'node:path';
import { Browser, findChromium } from './cdp.mjs';

const file = path.resolve(process.argv[2] || ''), seconds = Number(process.argv[3] || 5);
const chromium = findChromium();
if (!chromium || !fs.existsSync(file)) {
  console.error('usage: measure.mjs PAGE.html [SECONDS] (needs chromium)');
  process.exit(2);
}
const browser = await Browser.launch(chromium);
try {
  const page = await browser.newPage({ width: 1400, height: 950 });
  const t0 = Date.now();
  await page.goto('file://' + file);
  await page.waitUntil('document.body.dataset.ready', 120000);
  const ready = Date.now() - t0;
  const nav = await page.evaluate('performance.getEntriesByType("navigation")[0].loadEventEnd');
  // Count animation frames and the longest gaps between them while playing at 16x.
  await page.evaluate(`window.__frames = []; (function f(t) { window.__frames.push(t); requestAnimationFrame(f); })(0);
    document.getElementById('speed').value = '16'; document.getElementById('speed').dispatchEvent(new Event('change'));
    document.getElementById('play').click(); 0`);
  const simStart = Number(await page.evaluate('document.body.dataset.time'));
  await new Promise((r) => setTimeout(r, seconds * 1000));
  const r = await page.evaluate(`(() => { const f = window.__frames.slice(2), d = [];
    for (let i = 1; i < f.length; ++i) d.push(f[i] - f[i - 1]);
    d.sort((a, b) => a - b);
    return { frames: f.length, fps: 1000 * (f.length - 1) / (f.at(-1) - f[0]), median: d[d.length >> 1],
      p95: d[Math.floor(d.length * 0.95)], max: d.at(-1), time: Number(document.body.dataset.time),
      heap: performance.memory ? performance.memory.usedJSHeapSize : 0 }; })()`);
  console.log(`page ${(fs.statSync(file).size / 1e6).toFixed(1)} MB: ready after ${ready} ms ` +
    `(load event at ${nav.toFixed(0)} ms); playing at 16x for ${seconds} s: ${r.fps.toFixed(1)} frames/s, ` +
    `frame gap median ${r.median.toFixed(1)} ms, 95th ${r.p95.toFixed(1)} ms, max ${r.max.toFixed(1)} ms; ` +
    `simulated time ${simStart.toFixed(1)} -> ${r.time.toFixed(1)} s; JS heap ${(r.heap / 1e6).toFixed(0)} MB; ` +
    `errors: ${page.errors.length ? page.errors.join('; ') : 'none'}`);
} finally {
  await browser.close();
}
