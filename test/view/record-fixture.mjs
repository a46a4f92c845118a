#!/usr/bin/env node
// Records test/view/data/: a real 2 v 2 match on roost-server (sync mode, fixed seed) with each agent's belief
// log, and a goal for the left team made by the trainer (ball put in front of the right goal, rolling in).
// usage: node test/view/record-fixture.mjs BUILD_DIR [OUT_DIR]   (BUILD_DIR/bin has roost-server, roost-agent)
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const build = process.argv[2];
const out = path.resolve(process.argv[3] || path.join(root, 'test/view/data'));
if (!build) {
  console.error('usage: record-fixture.mjs BUILD_DIR [OUT_DIR]');
  process.exit(2);
}
fs.mkdirSync(path.join(out, 'agents'), { recursive: true });
const kGoalAt = 6.0, kStopAfter = 14;

const server = spawn(path.join(build, 'bin/roost-server'), ['--port', '0', '--monitor-port', '0', '--sync',
  '--seed', '3', '--stop-after', String(kStopAfter), '--kickoff-after', '2', '--monitor-interval', '5',
  '--log', path.join(out, 'goal.jsonl')], { stdio: ['ignore', 'pipe', 'inherit'] });
let text = '';
const ports = await new Promise((resolve, reject) => {
  server.stdout.on('data', (d) => {
    text += d;
    const a = /listening on port (\d+)/.exec(text), m = /monitor on port (\d+)/.exec(text);
    if (a && m) resolve({ agent: Number(a[1]), monitor: Number(m[1]) });
  });
  server.on('exit', () => reject(new Error('roost-server exited: ' + text)));
});

const agents = [];
for (const [team, side] of [['Roost', 'left'], ['RoostB', 'right']]) {
  for (const unum of [1, 2]) {
    agents.push(spawn(path.join(build, 'bin/roost-agent'), ['--host', '127.0.0.1', '--port', String(ports.agent),
      '--team', team, '--unum', String(unum), '--sync', '--conf', path.join(root, 'conf/agent.xml'),
      '--log-level', 'warn', '--belief-log', path.join(out, 'agents', side + unum + '.jsonl')],
    { stdio: 'inherit' }));
  }
}

// The monitor stream carries the simulation time; the trainer command goes in once it passes kGoalAt.
const monitor = net.connect(ports.monitor, '127.0.0.1');
let buffer = Buffer.alloc(0), sent = false;
monitor.on('data', (d) => {
  buffer = Buffer.concat([buffer, d]);
  while (buffer.length >= 4 && buffer.length >= 4 + buffer.readUInt32BE(0)) {
    const msg = buffer.subarray(4, 4 + buffer.readUInt32BE(0)).toString();
    buffer = buffer.subarray(4 + buffer.readUInt32BE(0));
    const t = /\(time ([0-9.]+)\)/.exec(msg);
    if (!sent && t && Number(t[1]) >= kGoalAt) {
      const cmd = Buffer.from('(playMode PlayOn)(ball (pos 13.6 0.4 0.042) (vel 4.5 0 0))');
      const len = Buffer.alloc(4);
      len.writeUInt32BE(cmd.length);
      monitor.write(Buffer.concat([len, cmd]));
      sent = true;
    }
  }
});
monitor.on('error', () => {});

const status = await new Promise((resolve) => server.on('exit', (code) => resolve(code)));
monitor.destroy();
await Promise.all(agents.map((a) => new Promise((resolve) => {
  if (a.exitCode !== null) resolve();
  else a.on('exit', resolve);
})));
console.log('recorded ' + out + ' (server exit status ' + status + ', trainer goal ' + (sent ? 'sent' : 'NOT sent') + ')');
process.exit(status === 0 && sent ? 0 : 1);
