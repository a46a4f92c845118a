// A small client of Chromium's DevTools protocol over --remote-debugging-pipe (fd 3 in, fd 4 out, messages
// ended by NUL): enough to open a page, evaluate script, send input and take screenshots, without npm.
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

export function findChromium() {
  if (process.env.ROOST_CHROMIUM) return fs.existsSync(process.env.ROOST_CHROMIUM) ? process.env.ROOST_CHROMIUM : null;
  for (const name of ['chromium', 'chromium-browser', 'google-chrome']) {
    const r = spawnSync('sh', ['-c', 'command -v ' + name], { encoding: 'utf8' });
    if (r.status === 0 && r.stdout.trim()) return r.stdout.trim();
  }
  return null;
}

export class Browser {
  static async launch(chromium) {
    const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'roost-view-test-'));
    const proc = spawn(chromium, ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      '--user-data-dir=' + profile, '--remote-debugging-pipe', '--hide-scrollbars', 'about:blank'],
    { stdio: ['ignore', 'ignore', 'pipe', 'pipe', 'pipe'] });
    const b = new Browser(proc, profile);
    await b.send('Target.setDiscoverTargets', { discover: true });
    return b;
  }

  constructor(proc, profile) {
    this.proc = proc;
    this.profile = profile;
    this.nextId = 1;
    this.pending = new Map();
    this.listeners = [];
    this.stderr = '';
    proc.stdio[2].on('data', (d) => { this.stderr += d; });
    let buffer = '';
    proc.stdio[4].on('data', (d) => {
      buffer += d.toString();
      let end;
      while ((end = buffer.indexOf('\0')) >= 0) {
        const msg = JSON.parse(buffer.slice(0, end));
        buffer = buffer.slice(end + 1);
        if (msg.id !== undefined && this.pending.has(msg.id)) {
          const { resolve, reject, method } = this.pending.get(msg.id);
          this.pending.delete(msg.id);
          if (msg.error) reject(new Error(method + ': ' + msg.error.message));
          else resolve(msg.result);
        } else if (msg.method) {
          for (const l of this.listeners) l(msg);
        }
      }
    });
    proc.on('exit', () => {
      for (const { reject, method } of this.pending.values()) reject(new Error(method + ': chromium exited\n' + this.stderr));
      this.pending.clear();
    });
  }

  send(method, params = {}, sessionId = undefined) {
    const id = this.nextId++;
    const msg = { id, method, params };
    if (sessionId) msg.sessionId = sessionId;
    return new Promise((resolve, reject) => {
      this.pending.set(id, { resolve, reject, method });
      this.proc.stdio[3].write(JSON.stringify(msg) + '\0');
    });
  }

  // Resolves with the first event `method` of the session that passes `filter`.
  waitFor(method, sessionId, filter = () => true, timeoutMs = 30000) {
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => {
        this.listeners = this.listeners.filter((l) => l !== listener);
        reject(new Error('no ' + method + ' within ' + timeoutMs + ' ms'));
      }, timeoutMs);
      const listener = (msg) => {
        if (msg.method !== method || msg.sessionId !== sessionId || !filter(msg.params)) return;
        clearTimeout(timer);
        this.listeners = this.listeners.filter((l) => l !== listener);
        resolve(msg.params);
      };
      this.listeners.push(listener);
    });
  }

  async newPage({ width = 1280, height = 900 } = {}) {
    const { targetId } = await this.send('Target.createTarget', { url: 'about:blank' });
    const { sessionId } = await this.send('Target.attachToTarget', { targetId, flatten: true });
    const page = new Page(this, targetId, sessionId);
    await page.send('Page.enable');
    await page.send('Runtime.enable');
    await page.send('Log.enable');
    await page.send('Network.enable');
    await page.send('Emulation.setDeviceMetricsOverride', { width, height, deviceScaleFactor: 1, mobile: false });
    return page;
  }

  async close() {
    try {
      await Promise.race([this.send('Browser.close'), new Promise((r) => setTimeout(r, 3000))]);
    } catch (e) {
      // already gone
    }
    // Chromium goes on writing its profile for a moment after Browser.close: wait until it has exited.
    const exited = () =>
      this.proc.exitCode !== null || this.proc.signalCode !== null
        ? Promise.resolve()
        : new Promise((r) => this.proc.once('exit', r));
    await Promise.race([exited(), new Promise((r) => setTimeout(r, 5000))]);
    if (this.proc.exitCode === null && this.proc.signalCode === null) {
      this.proc.kill('SIGKILL');
      await exited();
    }
    fs.rmSync(this.profile, { recursive: true, force: true, maxRetries: 10, retryDelay: 100 });
  }
}

export class Page {
  constructor(browser, targetId, sessionId) {
    this.browser = browser;
    this.targetId = targetId;
    this.sessionId = sessionId;
    this.errors = [];     // console errors, uncaught exceptions, error log entries
    this.requests = [];   // every URL the page asked for
    browser.listeners.push((msg) => {
      if (msg.sessionId !== sessionId) return;
      const p = msg.params;
      if (msg.method === 'Runtime.consoleAPICalled' && (p.type === 'error' || p.type === 'assert'))
        this.errors.push('console.' + p.type + ': ' + p.args.map((a) => a.value ?? a.description).join(' '));
      if (msg.method === 'Runtime.exceptionThrown')
        this.errors.push('exception: ' + (p.exceptionDetails.exception?.description || p.exceptionDetails.text));
      if (msg.method === 'Log.entryAdded' && p.entry.level === 'error') this.errors.push('log: ' + p.entry.text);
      if (msg.method === 'Network.requestWillBeSent') this.requests.push(p.request.url);
    });
  }

  send(method, params = {}) {
    return this.browser.send(method, params, this.sessionId);
  }

  async goto(url) {
    const loaded = this.browser.waitFor('Page.loadEventFired', this.sessionId);
    await this.send('Page.navigate', { url });
    await loaded;
  }

  async evaluate(expression) {
    const r = await this.send('Runtime.evaluate', { expression, returnByValue: true, awaitPromise: true });
    if (r.exceptionDetails) throw new Error('evaluate(' + expression + '): ' +
      (r.exceptionDetails.exception?.description || r.exceptionDetails.text));
    return r.result.value;
  }

  // Polls `expression` until it is truthy.
  async waitUntil(expression, timeoutMs = 20000) {
    const end = Date.now() + timeoutMs;
    for (;;) {
      const v = await this.evaluate(expression);
      if (v) return v;
      if (Date.now() > end) throw new Error('timed out waiting for ' + expression);
      await new Promise((r) => setTimeout(r, 50));
    }
  }

  async key(key, { code = key, shift = false } = {}) {
    const keyCodes = { ' ': 32, ArrowLeft: 37, ArrowRight: 39, Home: 36, End: 35, Escape: 27, '+': 187, '-': 189 };
    const base = { key, code, modifiers: shift ? 8 : 0, windowsVirtualKeyCode: keyCodes[key] || key.toUpperCase().charCodeAt(0) };
    await this.send('Input.dispatchKeyEvent', { type: 'keyDown', ...base, text: key.length === 1 ? key : undefined });
    await this.send('Input.dispatchKeyEvent', { type: 'keyUp', ...base });
  }

  async mouse(type, x, y) {
    await this.send('Input.dispatchMouseEvent', { type, x, y, button: type === 'mouseMoved' ? 'none' : 'left',
      clickCount: type === 'mouseMoved' ? 0 : 1 });
  }

  async click(x, y) {
    await this.mouse('mouseMoved', x, y);
    await this.mouse('mousePressed', x, y);
    await this.mouse('mouseReleased', x, y);
  }

  async screenshot(file) {
    const { data } = await this.send('Page.captureScreenshot', { format: 'png' });
    fs.writeFileSync(file, Buffer.from(data, 'base64'));
  }

  // Lets `ms` of virtual time pass (timers and animation frames run, no wall-clock waiting).
  async advanceVirtualTime(ms) {
    const expired = this.browser.waitFor('Emulation.virtualTimeBudgetExpired', this.sessionId);
    await this.send('Emulation.setVirtualTimePolicy', { policy: 'advance', budget: ms });
    await expired;
  }
}
