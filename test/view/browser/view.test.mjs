// Browser tests of the roost-view page in headless Chromium (docs/view.md). Run directly with node:
//   ROOST_VIEW_BIN=build/bin/roost-view ROOST_VIEW_ARTEFACTS=build/view-artefacts node test/view/browser/view.test.mjs
// Exits 77 (ctest: skipped) with a message when Chromium is not installed.
import { after, before, describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import zlib from 'node:zlib';
import { Browser, findChromium } from './cdp.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const data = path.resolve(here, '../data');
const viewBin = process.env.ROOST_VIEW_BIN;
const artefacts = path.resolve(process.env.ROOST_VIEW_ARTEFACTS || 'view-artefacts');
const chromium = findChromium();
if (!chromium) {
  console.log('view browser tests: SKIPPED: chromium is not installed (scripts/setup installs it; or set ROOST_CHROMIUM)');
  process.exit(77);
}
if (!viewBin || !fs.existsSync(viewBin)) {
  console.error('view browser tests: set ROOST_VIEW_BIN to the roost-view binary');
  process.exit(2);
}
fs.mkdirSync(artefacts, { recursive: true });

// The recorded fixture, read here independently of roost-view.
const gameLines = fs.readFileSync(path.join(data, 'goal.jsonl'), 'utf8').trim().split('\n').map((l) => JSON.parse(l));
const goalLine = gameLines.find((l) => l.mode === 'Goal_Left');
const COLOR = { left: [47, 111, 223], right: [217, 52, 43] };

function roostView(args) {
  return spawnSync(viewBin, args, { encoding: 'utf8' });
}
function makePage(name, args) {
  const out = path.join(artefacts, name);
  const r = roostView([...args, '-o', out]);
  return { out, ...r };
}
// The pixel (r, g, b) at (x, y) of an 8-bit RGB or RGBA PNG, decoded here (zlib and the five row filters).
function pngPixel(png, x, y) {
  const w = png.readUInt32BE(16), h = png.readUInt32BE(20), type = png[25], bpp = type === 6 ? 4 : 3;
  assert.ok(png[24] === 8 && (type === 6 || type === 2) && png[28] === 0, 'an 8-bit RGB(A) PNG without interlace');
  const idat = [];
  for (let o = 8; o < png.length;) {
    const len = png.readUInt32BE(o), kind = png.toString('ascii', o + 4, o + 8);
    if (kind === 'IDAT') idat.push(png.subarray(o + 8, o + 8 + len));
    o += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat)), stride = w * bpp, out = Buffer.alloc(stride * h);
  for (let r = 0; r < h; ++r) {
    const f = raw[r * (stride + 1)], line = raw.subarray(r * (stride + 1) + 1, (r + 1) * (stride + 1));
    for (let i = 0; i < stride; ++i) {
      const a = i >= bpp ? out[r * stride + i - bpp] : 0, b = r > 0 ? out[(r - 1) * stride + i] : 0;
      const c = i >= bpp && r > 0 ? out[(r - 1) * stride + i - bpp] : 0;
      const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
      const pred = [0, a, b, (a + b) >> 1, pa <= pb && pa <= pc ? a : pb <= pc ? b : c][f];
      out[r * stride + i] = (line[i] + pred) & 255;
    }
  }
  return Array.from(out.subarray(y * stride + x * bpp, y * stride + x * bpp + 3));
}
const url = (file, fragment = '') => 'file://' + file + (fragment ? '#' + fragment : '');
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

let browser, page, goalPage;
before(async () => {
  const made = makePage('goal.html', [path.join(data, 'goal.jsonl'), '--agents', path.join(data, 'agents')]);
  assert.equal(made.status, 0, made.stderr);
  goalPage = made.out;
  browser = await Browser.launch(chromium);
  page = await browser.newPage();
});
after(async () => {
  if (browser) await browser.close();
});

async function open(file, fragment) {
  await page.goto('about:blank');
  page.errors.length = 0;
  page.requests.length = 0;
  await page.goto(url(file, fragment));
  return page.waitUntil('document.body.dataset.ready');
}
const text = (id) => page.evaluate(`document.getElementById(${JSON.stringify(id)}).textContent`);
const dataset = () => page.evaluate('({...document.body.dataset})');
// Waits until the page shows `value` in document.body.dataset[key] (and fails with what it shows instead).
async function shown(key, value) {
  try {
    await page.waitUntil(`document.body.dataset[${JSON.stringify(key)}] === ${JSON.stringify(value)}`, 5000);
  } catch (e) {
    assert.equal((await dataset())[key], value);
  }
}

// Where the page must draw field point (x, y): the canvas shows 33 x 23 m, the field's 30 x 20 m with 1.5 m
// around it, x to the right and y up.
async function pixelOf(x, y) {
  const r = await page.evaluate('(() => { const b = document.getElementById("field").getBoundingClientRect();' +
    ' return {left: b.left, top: b.top, width: b.width, height: b.height}; })()');
  return { x: r.left + (x + 16.5) / 33 * r.width, y: r.top + (11.5 - y) / 23 * r.height, scale: r.width / 33 };
}
async function colourAt(px, py) {
  return page.evaluate(`(() => { const c = document.getElementById('field'), b = c.getBoundingClientRect();
    const k = c.width / b.width;
    return Array.from(c.getContext('2d').getImageData(Math.round((${px} - b.left) * k),
      Math.round((${py} - b.top) * k), 1, 1).data).slice(0, 3); })()`);
}
const near = (a, b, tol = 12) => a.every((v, i) => Math.abs(v - b[i]) <= tol);

// A recorded line at an even cycle (a frame), in PlayOn, whose robot stands clear of every other.
function clearRobotLine() {
  for (let i = 0; i < gameLines.length; i += 2) {
    const l = gameLines[i];
    if (l.mode !== 'PlayOn') continue;
    for (const a of l.agents) {
      const others = l.agents.filter((b) => b !== a).map((b) => b.pos);
      others.push(l.ball);
      if (!a.fallen && others.every((p) => Math.hypot(p[0] - a.pos[0], p[1] - a.pos[1]) > 1.5)) return { line: l, agent: a };
    }
  }
  throw new Error('no clear robot in the fixture');
}

describe('roost-view page', () => {
  it('loads with no console errors and asks for nothing on the network', async () => {
    assert.equal(await open(goalPage), 'yes');
    await sleep(300);
    assert.deepEqual(page.errors, []);
    assert.deepEqual(page.requests.filter((u) => !u.startsWith('file:') && !u.startsWith('data:')), []);
    assert.equal(await page.evaluate('document.getElementById("message").hidden'), true);
    assert.equal(await text('team-left'), gameLines.at(-1).agents.find((a) => a.team === 'left').name);
    assert.equal(await text('team-right'), gameLines.at(-1).agents.find((a) => a.team === 'right').name);
  });

  it('shows the score, play mode and game time of a chosen moment', async () => {
    assert.ok(goalLine, 'the fixture has a Goal_Left');
    // A frame (roost-view keeps every second cycle) one second into the goal.
    const atGoal = gameLines.find((l, i) => i % 2 === 0 && l.t >= goalLine.t + 1 && l.mode === 'Goal_Left');
    await open(goalPage, 't=' + atGoal.t);
    assert.equal(await text('score'), atGoal.score[0] + ' : ' + atGoal.score[1]);
    assert.equal(await text('mode'), 'Goal_Left');
    const gt = atGoal.game_time, clock = String(Math.floor(gt / 60)).padStart(2, '0') + ':' +
      (gt % 60).toFixed(1).padStart(4, '0');
    assert.equal(await text('clock'), clock);

    const before = gameLines.filter((l) => l.t < goalLine.t && l.mode === 'PlayOn').at(-1);
    await open(goalPage, 't=' + before.t);
    assert.equal(await text('score'), before.score[0] + ' : ' + before.score[1]);
    assert.equal(await text('mode'), 'PlayOn');
  });

  it('draws a robot at the pixel of its field position, and hovering or clicking it shows its details', async () => {
    const { line, agent } = clearRobotLine();
    await open(goalPage, 't=' + line.t);
    const p = await pixelOf(agent.pos[0], agent.pos[1]);
    // Four points inside the body (diagonals, clear of the number and the heading stroke) in the team colour.
    const r = 0.32 * p.scale * 0.6;
    for (const [dx, dy] of [[1, 1], [1, -1], [-1, 1], [-1, -1]]) {
      const c = await colourAt(p.x + dx * r * 0.7, p.y + dy * r * 0.7);
      assert.ok(near(c, COLOR[agent.team]), `colour ${c} at ${agent.team} ${agent.unum} (${agent.pos}) is not the team's`);
    }
    // 1.5 m away there is grass, not the robot.
    assert.ok(!near(await colourAt(p.x + 1.5 * p.scale, p.y), COLOR[agent.team]));

    await page.mouse('mouseMoved', p.x, p.y);
    await page.waitUntil('!document.getElementById("tooltip").hidden');
    const tip = await text('tooltip');
    assert.match(tip, new RegExp('number: ' + agent.unum + '\\b'));
    assert.match(tip, /fallen: no/);
    await page.click(p.x, p.y);
    await page.waitUntil(`document.getElementById('details-title').textContent === '${agent.team} ${agent.unum}'`);
    const shown = /position(-?[0-9.]+), (-?[0-9.]+) m/.exec(await text('details-body'));
    assert.ok(shown && Math.abs(Number(shown[1]) - agent.pos[0]) < 0.006 && Math.abs(Number(shown[2]) - agent.pos[1]) < 0.006,
      'details ' + (shown && shown[0]) + ' for ' + agent.pos);
  });

  it('play, pause, step, speed and the timeline change what is shown', async () => {
    const start = gameLines.find((l) => l.mode === 'PlayOn');
    await open(goalPage, 't=' + start.t);
    const t0 = Number((await dataset()).time);
    await page.key(' ');
    assert.equal((await dataset()).playing, 'true');
    assert.equal(await text('play'), 'Pause');
    await page.waitUntil(`Number(document.body.dataset.time) > ${t0 + 0.2}`);
    await page.key(' ');
    const paused = await dataset();
    assert.equal(paused.playing, 'false');
    await sleep(300);
    assert.equal((await dataset()).time, paused.time);

    await page.key('ArrowRight');
    await shown('frame', String(Number(paused.frame) + 1));
    await page.click(...Object.values(await page.evaluate(`(() => { const b = document.getElementById('step-back')
      .getBoundingClientRect(); return [b.left + b.width / 2, b.top + b.height / 2]; })()`)));
    await shown('frame', paused.frame);

    await page.key('+');
    await page.key('+');
    await shown('speed', '4');
    assert.equal(await page.evaluate('document.getElementById("speed").value'), '4');
    await page.key('-');
    await page.key('-');
    await page.key('-');
    await page.key('-');
    await shown('speed', '0.25');

    // A click three quarters along the timeline goes three quarters into the match.
    const bar = await page.evaluate(`(() => { const b = document.getElementById('scrub').getBoundingClientRect();
      return {left: b.left, width: b.width, y: b.top + b.height / 2}; })()`);
    await page.click(bar.left + 0.75 * bar.width, bar.y);
    const first = gameLines[0].t, last = gameLines.at(-1).t;
    const t = Number((await dataset()).time);
    assert.ok(Math.abs((t - first) / (last - first) - 0.75) < 0.05, `time ${t} after the click at 3/4`);
    const atClick = gameLines.filter((l) => l.t <= t + 1e-6).at(-1);
    assert.equal(await text('mode'), atClick.mode);
    assert.equal(await text('score'), atClick.score[0] + ' : ' + atClick.score[1]);
    await page.key('Home');
    assert.equal(Number((await dataset()).time), first);
    await page.key('g');
    assert.equal(Number((await dataset()).time), gameLines.find((l) => l.score[0] + l.score[1] > 0).t);
    assert.equal(await text('score'), '1 : 0');
  });

  it('overlays a selected robot\'s belief with its error', async () => {
    const frameTimes = new Set(gameLines.filter((g, i) => i % 2 === 0).map((g) => g.t));
    const belief = fs.readFileSync(path.join(data, 'agents/left1.jsonl'), 'utf8').trim().split('\n')
      .map((l) => JSON.parse(l)).find((b) => b.pose && b.t > 4 && frameTimes.has(b.t));
    const truth = gameLines.find((g) => g.t === belief.t).agents.find((a) => a.team === 'left' && a.unum === 1);
    await open(goalPage, 't=' + belief.t + '&select=left1');
    const body = await text('details-body');
    const error = Math.hypot(belief.pose[0] - truth.pos[0], belief.pose[1] - truth.pos[1]);
    const shown = /pose error([0-9.]+) m/.exec(body);
    assert.ok(shown, body);
    assert.ok(Math.abs(Number(shown[1]) - error) <= 0.011, `shown ${shown[1]}, expected ${error.toFixed(3)}`);
    assert.match(body, /belief sd/);
    // The ghost: the ellipse and the ghost body are drawn in yellow around the believed position.
    const p = await pixelOf(belief.pose[0], belief.pose[1]);
    assert.ok(await page.evaluate(`(() => { const c = document.getElementById('field'), b = c.getBoundingClientRect();
      const k = c.width / b.width, r = Math.ceil(0.5 * ${p.scale} * k);
      const d = c.getContext('2d').getImageData(Math.round((${p.x} - b.left) * k) - r,
        Math.round((${p.y} - b.top) * k) - r, 2 * r, 2 * r).data;
      for (let i = 0; i < d.length; i += 4) if (d[i] > 230 && d[i + 1] > 200 && d[i + 2] < 120) return true;
      return false; })()`), 'no yellow belief drawing around the believed position');
    assert.deepEqual(page.errors, []);
  });

  it('keeps a screenshot of the goal', async () => {
    await open(goalPage, 't=' + (goalLine.t + 0.5) + '&select=left1');
    const file = path.join(artefacts, 'view-goal.png');
    await page.screenshot(file);
    const png = fs.readFileSync(file);
    assert.equal(png.subarray(1, 4).toString(), 'PNG');
    assert.ok(png.length > 10000);
  });

  it('a truncated log gives a clear message from roost-view and in the page', async () => {
    const whole = fs.readFileSync(path.join(data, 'goal.jsonl'), 'utf8');
    const lines = whole.split('\n');
    const cut = lines.slice(0, 300).join('\n') + '\n' + lines[300].slice(0, 200);
    const log = path.join(artefacts, 'truncated.jsonl');
    fs.writeFileSync(log, cut);
    const made = makePage('truncated.html', [log]);
    assert.equal(made.status, 1);
    assert.match(made.stderr, /truncated\.jsonl:301: truncated/);
    assert.equal(await open(made.out), 'yes');  // the 300 cycles before it still play
    assert.equal(await page.evaluate('document.getElementById("message").hidden'), false);
    assert.match(await text('message'), /truncated\.jsonl:301: truncated.*showing the 300 cycles before it/s);
    assert.deepEqual(page.errors, []);
  });

  it('a log with no readable cycle gives a message, not a blank page', async () => {
    const log = path.join(artefacts, 'garbage.jsonl');
    fs.writeFileSync(log, 'this is not a game log\n');
    const made = makePage('garbage.html', [log]);
    assert.equal(made.status, 1);
    assert.match(made.stderr, /garbage\.jsonl:1: not valid JSON/);
    assert.equal(await open(made.out), 'error');
    assert.match(await text('message'), /holds no cycle that could be read[\s\S]*garbage\.jsonl:1/);
    // The field is still drawn.
    const p = await pixelOf(5, 5);
    assert.ok(!near(await colourAt(p.x, p.y), [0, 0, 0], 5));
  });

  it('a damaged page says so', async () => {
    const damaged = path.join(artefacts, 'damaged.html');
    fs.writeFileSync(damaged, fs.readFileSync(goalPage, 'utf8').replace(/"poses":"[A-Za-z0-9+/]{8}/, '"poses":"!!!!!!!!'));
    assert.equal(await open(damaged), 'error');
    assert.match(await text('message'), /damaged/);
  });

  it('--png and --heatmap write pictures of the page', async () => {
    for (const [name, args] of [['frame.png', ['--png', String(goalLine.t)]], ['heatmap.png', ['--heatmap', 'left']]]) {
      const out = path.join(artefacts, name);
      const r = roostView([path.join(data, 'goal.jsonl'), ...args, '--size', '900x640', '-o', out]);
      assert.equal(r.status, 0, r.stderr);
      const png = fs.readFileSync(out);
      assert.equal(png.subarray(1, 4).toString(), 'PNG');
      assert.equal(png.readUInt32BE(16), 900);  // IHDR width
      assert.equal(png.readUInt32BE(20), 640);
      // The field is in the picture: grass a quarter of the way across, below the scoreboard.
      const [red, green, blue] = pngPixel(png, 225, 450);
      assert.ok(green > 90 && green > red + 40 && green > blue + 40, `no grass in ${name} at (225, 450): ${[red, green, blue]}`);
    }
    const bad = roostView([path.join(data, 'goal.jsonl'), '--heatmap', 'nobody', '-o', path.join(artefacts, 'x.png')]);
    assert.notEqual(bad.status, 0);
    assert.match(bad.stderr, /no team 'nobody'/);
  });
});
