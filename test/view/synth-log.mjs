#!/usr/bin/env node
// Writes a synthetic roost-server game log (docs/game-log.md) of CYCLES cycles with 11 v 11 robots moving
// smoothly, a goal now and then and the play modes around it: for measuring the viewer on a full match
// (30,000 cycles) where no real one has been recorded. Deterministic: the same arguments give the same file.
// With AGENTS_DIR it also writes a belief log (docs/agent-log.md) per robot: the truth plus a small error.
// usage: node test/view/synth-log.mjs CYCLES OUT.jsonl [AGENTS_DIR]
import fs from 'node:fs';
import path from 'node:path';

const cycles = Number(process.argv[2]), out = process.argv[3], agentsDir = process.argv[4];
if (!(cycles > 0) || !out) {
  console.error('usage: synth-log.mjs CYCLES OUT.jsonl [AGENTS_DIR]');
  process.exit(2);
}
const beliefs = [];
if (agentsDir) fs.mkdirSync(agentsDir, { recursive: true });
let seed = 12345;
const random = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
const f = (v, d) => (Math.abs(v) < 0.5 * 10 ** -d ? 0 : v).toFixed(d);

const robots = [];
for (const side of ['left', 'right'])
  for (let unum = 1; unum <= 11; ++unum)
    robots.push({ side, unum, type: unum % 5, x: (side === 'left' ? -1 : 1) * (2 + unum * 1.2), y: (unum % 7 - 3) * 2,
      phase: random() * 6.28, belief: agentsDir ? { fd: 0, lines: [] } : null });
for (const r of robots) if (r.belief) r.belief.fd = fs.openSync(path.join(agentsDir, r.side + r.unum + '.jsonl'), 'w');
const fd = fs.openSync(out, 'w');
let chunk = [], score = [0, 0], mode = 'BeforeKickOff', modeUntil = 3;
for (let i = 0; i < cycles; ++i) {
  const t = i * 0.02, half = t < 300 ? 0 : 1;
  if (t >= modeUntil) {
    if (mode === 'BeforeKickOff' || mode.startsWith('Goal') || mode.startsWith('KickOff')) mode = 'PlayOn';
    modeUntil = Infinity;
  }
  if (mode === 'PlayOn' && i % 4000 === 3999) {  // a goal every 80 s
    const left = (i / 4000) % 2 < 1;
    score[left ? 0 : 1]++;
    mode = left ? 'Goal_Left' : 'Goal_Right';
    modeUntil = t + 3;
  }
  if (Math.abs(t - 300) < 0.01) {
    mode = 'KickOff_Right';
    modeUntil = t + 1;
  }
  const bx = 12 * Math.sin(t / 23), by = 7 * Math.sin(t / 17);
  const agents = robots.map((r) => {
    const x = r.x + 3 * Math.sin(t / 9 + r.phase) + (bx - r.x) * 0.2, y = r.y + 2 * Math.cos(t / 7 + r.phase);
    const yaw = Math.atan2(by - y, bx - x) - Math.PI / 2;  // body y axis towards the ball
    const fallen = Math.sin(t / 5 + r.phase * 3) > 0.995;
    if (r.belief) {
      const e = 0.1 * Math.sin(t / 3 + r.phase), h = (yaw + Math.PI / 2) * 180 / Math.PI + 5 * e;
      r.belief.lines.push('{"t":' + f(t, 2) + ',"unum":' + r.unum + ',"team":"' + (r.side === 'left' ? 'Roost' : 'RoostB') +
        '","side":"' + r.side + '","pose":[' + f(x + e, 4) + ',' + f(y - e, 4) + ',' + f(((h + 540) % 360) - 180, 2) +
        '],"pose_sd":[' + f(0.05 + Math.abs(e), 4) + ',' + f(0.04 + Math.abs(e), 4) + ',2.50],"naive":null,"ball":[' +
        f(bx + e, 4) + ',' + f(by, 4) + '],"ball_seen_age":0.06,"fallen":' + fallen + '}\n');
      if (r.belief.lines.length === 500) {
        fs.writeSync(r.belief.fd, r.belief.lines.join(''));
        r.belief.lines = [];
      }
    }
    return '{"team":"' + r.side + '","name":"' + (r.side === 'left' ? 'Roost' : 'RoostB') + '","unum":' + r.unum +
      ',"type":' + r.type + ',"pos":[' + f(x, 4) + ',' + f(y, 4) + ',0.3500],"quat":[' + f(Math.cos(yaw / 2), 5) +
      ',0,0,' + f(Math.sin(yaw / 2), 5) + '],"fallen":' + fallen + '}';
  });
  chunk.push('{"t":' + f(t, 2) + ',"game_time":' + f(mode === 'BeforeKickOff' ? 0 : t - 3 + half * 0, 2) +
    ',"mode":"' + mode + '","score":[' + score[0] + ',' + score[1] + '],"ball":[' + f(bx, 4) + ',' + f(by, 4) +
    ',0.0420],"agents":[' + agents.join(',') + ']}\n');
  if (chunk.length === 500) {
    fs.writeSync(fd, chunk.join(''));
    chunk = [];
  }
}
fs.writeSync(fd, chunk.join(''));
fs.closeSync(fd);
for (const r of robots) {
  if (!r.belief) continue;
  fs.writeSync(r.belief.fd, r.belief.lines.join(''));
  fs.closeSync(r.belief.fd);
}
