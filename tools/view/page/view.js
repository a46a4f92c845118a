// The roost-view page: plays back the match data that roost-view put in #roost-data (docs/view.md).
(function () {
  'use strict';

  // Field geometry of rcssserver3d (PROTOCOL.md), metres.
  const FIELD = { length: 30, width: 20, goalWidth: 2.1, goalDepth: 0.6, penaltyWidth: 6.0, penaltyDepth: 1.8,
    circle: 2.0 };
  const MARGIN = 1.5;  // drawn around the field, so the canvas shows 33 x 23 m
  const VIEW_W = FIELD.length + 2 * MARGIN, VIEW_H = FIELD.width + 2 * MARGIN;
  const LANDMARKS = [
    ['F1L', -15, 10], ['F2L', -15, -10], ['F1R', 15, 10], ['F2R', 15, -10],
    ['G1L', -15, 1.05], ['G2L', -15, -1.05], ['G1R', 15, 1.05], ['G2R', 15, -1.05]];
  const COLOR = { left: '#2f6fdf', right: '#d9342b' };
  const GHOST = { left: 'rgba(120, 170, 255, 0.55)', right: 'rgba(255, 140, 120, 0.55)' };
  const ROBOT_RADIUS = 0.32, BALL_RADIUS = 0.13;  // drawn larger than life to be seen
  const SPEEDS = [0.25, 0.5, 1, 2, 4, 8, 16];
  const MISSING = -32768;
  const BELIEF_VALUES = 10;

  const $ = (id) => document.getElementById(id);
  const canvas = $('field'), ctx = canvas.getContext('2d');
  const marks = $('marks'), scrub = $('scrub'), tooltip = $('tooltip');

  function showMessage(kind, text) {
    const m = $('message');
    if (m.classList.contains('error') && kind !== 'error') return;  // an error stays on top
    m.className = kind;
    m.textContent = text;
    m.hidden = false;
  }
  window.addEventListener('error', (e) => showMessage('error', 'The viewer failed: ' + e.message));

  // ---- data ----
  const littleEndian = new Uint8Array(new Uint16Array([1]).buffer)[0] === 1;
  function bytes(b64, what) {
    let s;
    try {
      s = atob(b64);
    } catch (e) {
      throw new Error('the data is damaged: "' + what + '" is not base64');
    }
    const u = new Uint8Array(s.length);
    for (let i = 0; i < s.length; ++i) u[i] = s.charCodeAt(i);
    return u;
  }
  function swapped(u, size) {
    if (littleEndian) return u;
    for (let i = 0; i < u.length; i += size) u.subarray(i, i + size).reverse();
    return u;
  }
  function int16(b64, what, n) {
    const u = bytes(b64, what);
    if (u.length !== 2 * n) throw new Error('the data is damaged: "' + what + '" holds ' + u.length / 2 +
      ' values instead of ' + n);
    return new Int16Array(swapped(u, 2).buffer);
  }
  function int32(b64, what, n) {
    const u = bytes(b64, what);
    if (u.length !== 4 * n) throw new Error('the data is damaged: "' + what + '" holds ' + u.length / 4 +
      ' values instead of ' + n);
    return new Int32Array(swapped(u, 4).buffer);
  }

  function load() {
    const text = $('roost-data').textContent;
    if (text.indexOf('@ROOST' + '_DATA@') >= 0) throw new Error('This is the page template without a match: run ' +
      'roost-view GAME.jsonl to make a page.');
    let d;
    try {
      d = JSON.parse(text);
    } catch (e) {
      throw new Error('the match data in this page is damaged (' + e.message + ')');
    }
    if (d.format !== 1) throw new Error('this page holds match data of an unknown format ' + d.format);
    const F = d.frames, S = d.slots.length;
    const m = {
      source: d.source, frames: F, stride: d.stride, cycles: d.cycles, teams: d.teams || {}, slots: d.slots,
      t: int32(d.t, 't', F), gameTime: int32(d.gameTime, 'gameTime', F), ball: int16(d.ball, 'ball', 3 * F),
      poses: int16(d.poses, 'poses', 3 * F * S), flags: bytes(d.flags, 'flags'),
      modes: d.modes, scores: d.scores, events: d.events, problems: d.problems || [], beliefs: new Map(),
    };
    if (m.flags.length !== F * S) throw new Error('the data is damaged: "flags" has the wrong length');
    for (const b of d.beliefs || []) {
      m.beliefs.set(b.side + b.unum, {
        source: b.source, lines: b.lines, matched: b.matched, behaviors: b.behaviors,
        values: int16(b.values, 'beliefs of ' + b.side + ' ' + b.unum, BELIEF_VALUES * F),
      });
    }
    return m;
  }

  // ---- time lookups ----
  // The last index i with key(i) <= v, or -1.
  function lastAtOrBefore(n, key, v) {
    let lo = 0, hi = n - 1, found = -1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (key(mid) <= v) {
        found = mid;
        lo = mid + 1;
      } else {
        hi = mid - 1;
      }
    }
    return found;
  }
  const centis = (s) => Math.round(s * 100);
  function changeAt(list, time) {  // list of [centis, ...], sorted
    const i = lastAtOrBefore(list.length, (k) => list[k][0], centis(time));
    return i < 0 ? null : list[i];
  }

  // ---- state ----
  const view = {
    match: null, time: 0, frame: 0, playing: false, speed: 1, selected: null, hover: null, heatmap: null,
    showBeliefs: true, shot: false, ppm: 10, dirty: true, lastTick: null, fieldImage: null, heat: null,
  };

  const slotKey = (s) => s.side + s.unum;
  function frameOf(time) {
    const m = view.match;
    return Math.max(0, lastAtOrBefore(m.frames, (i) => m.t[i], centis(time) + 0.5));
  }
  function present(s, f) {
    return (view.match.flags[s * view.match.frames + f] & 1) !== 0;
  }
  function fallen(s, f) {
    return (view.match.flags[s * view.match.frames + f] & 2) !== 0;
  }
  function rawPose(s, f) {
    const p = view.match.poses, i = 3 * (s * view.match.frames + f);
    return { x: p[i] / 1000, y: p[i + 1] / 1000, h: p[i + 2] / 100 };
  }
  // The robot's pose at the current time, between two frames when they are close in time and place.
  function pose(s) {
    const m = view.match, f = view.frame;
    if (!present(s, f)) return null;
    const a = rawPose(s, f);
    a.fallen = fallen(s, f);
    if (f + 1 < m.frames && present(s, f + 1)) {
      const dt = (m.t[f + 1] - m.t[f]) / 100, u = (view.time - m.t[f] / 100) / dt;
      const b = rawPose(s, f + 1);
      if (dt > 0 && dt <= 0.2 && u > 0 && u < 1 && Math.hypot(b.x - a.x, b.y - a.y) < 1) {
        a.x += (b.x - a.x) * u;
        a.y += (b.y - a.y) * u;
        let dh = b.h - a.h;
        if (dh > 180) dh -= 360;
        if (dh < -180) dh += 360;
        a.h += dh * u;
      }
    }
    return a;
  }
  function ballAt() {
    const m = view.match, f = view.frame, b = m.ball;
    const v = [b[3 * f], b[3 * f + 1], b[3 * f + 2]];
    if (v[0] === MISSING || v[1] === MISSING) return null;
    const p = { x: v[0] / 1000, y: v[1] / 1000, z: v[2] === MISSING ? 0 : v[2] / 1000 };
    if (f + 1 < m.frames) {
      const dt = (m.t[f + 1] - m.t[f]) / 100, u = (view.time - m.t[f] / 100) / dt;
      const n = [b[3 * f + 3], b[3 * f + 4], b[3 * f + 5]];
      if (dt > 0 && dt <= 0.2 && u > 0 && u < 1 && n[0] !== MISSING && n[1] !== MISSING &&
        Math.hypot(n[0] - v[0], n[1] - v[1]) < 1000) {
        p.x += (n[0] / 1000 - p.x) * u;
        p.y += (n[1] / 1000 - p.y) * u;
      }
    }
    return p;
  }
  function beliefOf(s) {
    const track = view.match.beliefs.get(slotKey(view.match.slots[s]));
    if (!track) return null;
    const v = track.values.subarray(BELIEF_VALUES * view.frame, BELIEF_VALUES * (view.frame + 1));
    const val = (i, scale) => v[i] === MISSING ? null : v[i] / scale;
    const behavior = changeAt(track.behaviors, view.time);
    return {
      track, x: val(0, 1000), y: val(1, 1000), h: val(2, 100), sdX: val(3, 1000), sdY: val(4, 1000),
      sdH: val(5, 100), ballX: val(6, 1000), ballY: val(7, 1000), ballAge: val(8, 100),
      fallen: v[9] === 1, logged: v[9] !== MISSING, behavior: behavior ? behavior[1] : '',
    };
  }

  // ---- geometry ----
  const px = (x) => (x + VIEW_W / 2) * view.ppm;
  const py = (y) => (VIEW_H / 2 - y) * view.ppm;
  const fieldX = (cx) => cx / view.ppm - VIEW_W / 2;
  const fieldY = (cy) => VIEW_H / 2 - cy / view.ppm;

  function resize() {
    const stage = $('stage');
    const top = stage.getBoundingClientRect().top;
    const controls = view.shot ? 0 : $('controls').getBoundingClientRect().height;
    const availW = stage.clientWidth, availH = window.innerHeight - top - controls - 8;
    view.ppm = Math.max(4, Math.min(availW / VIEW_W, availH / VIEW_H));
    const w = Math.floor(VIEW_W * view.ppm), h = Math.floor(VIEW_H * view.ppm);
    view.ppm = w / VIEW_W;
    const dpr = window.devicePixelRatio || 1;
    canvas.style.width = w + 'px';
    canvas.style.height = h + 'px';
    canvas.width = Math.round(w * dpr);
    canvas.height = Math.round(h * dpr);
    view.fieldImage = drawFieldImage(w, h, dpr);
    marks.width = Math.round(marks.clientWidth * dpr);
    marks.height = Math.round(marks.clientHeight * dpr);
    drawMarks();
    view.dirty = true;
  }

  function drawFieldImage(w, h, dpr) {
    const img = document.createElement('canvas');
    img.width = Math.round(w * dpr);
    img.height = Math.round(h * dpr);
    const g = img.getContext('2d');
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.fillStyle = '#2d6b35';
    g.fillRect(0, 0, w, h);
    // mown stripes, 2.5 m wide
    g.fillStyle = '#327a3b';
    for (let x = -15, k = 0; x < 15; x += 2.5, ++k)
      if (k % 2 === 0) g.fillRect(px(x), py(10), 2.5 * view.ppm, 20 * view.ppm);
    g.strokeStyle = '#f4f4f4';
    g.lineWidth = Math.max(1, 0.05 * view.ppm);
    const L = FIELD.length / 2, W = FIELD.width / 2;
    g.strokeRect(px(-L), py(W), FIELD.length * view.ppm, FIELD.width * view.ppm);
    g.beginPath();
    g.moveTo(px(0), py(W));
    g.lineTo(px(0), py(-W));
    g.stroke();
    g.beginPath();
    g.arc(px(0), py(0), FIELD.circle * view.ppm, 0, 2 * Math.PI);
    g.stroke();
    g.fillStyle = '#f4f4f4';
    g.beginPath();
    g.arc(px(0), py(0), Math.max(1.5, 0.08 * view.ppm), 0, 2 * Math.PI);
    g.fill();
    const pw = FIELD.penaltyWidth / 2, pd = FIELD.penaltyDepth;
    g.strokeRect(px(-L), py(pw), pd * view.ppm, 2 * pw * view.ppm);
    g.strokeRect(px(L - pd), py(pw), pd * view.ppm, 2 * pw * view.ppm);
    // goals behind the goal lines, in the colour of the team that defends them
    const gw = FIELD.goalWidth / 2, gd = FIELD.goalDepth;
    for (const [side, x0] of [['left', -L - gd], ['right', L]]) {
      g.fillStyle = side === 'left' ? 'rgba(47, 111, 223, 0.45)' : 'rgba(217, 52, 43, 0.45)';
      g.fillRect(px(x0), py(gw), gd * view.ppm, 2 * gw * view.ppm);
      g.strokeRect(px(x0), py(gw), gd * view.ppm, 2 * gw * view.ppm);
    }
    g.font = Math.max(9, Math.round(0.45 * view.ppm)) + 'px sans-serif';
    g.textBaseline = 'middle';
    for (const [name, x, y] of LANDMARKS) {
      const flag = name[0] === 'F';
      g.fillStyle = flag ? '#ffd23f' : '#ffffff';
      g.beginPath();
      g.arc(px(x), py(y), Math.max(2.5, 0.12 * view.ppm), 0, 2 * Math.PI);
      g.fill();
      g.fillStyle = 'rgba(255, 255, 255, 0.8)';
      g.textAlign = x < 0 ? 'right' : 'left';
      const dx = (x < 0 ? -0.3 : 0.3) * view.ppm, dy = (flag ? (y > 0 ? -0.4 : 0.4) : (y > 0 ? -0.3 : 0.3)) * view.ppm;
      g.fillText(name, px(x) + dx, py(y) + dy);
    }
    return img;
  }

  // ---- drawing ----
  function robotShape(g, x, y, hDeg, r) {
    const a = -hDeg * Math.PI / 180;  // canvas y points down
    g.beginPath();
    g.arc(px(x), py(y), r, 0, 2 * Math.PI);
    g.moveTo(px(x) + Math.cos(a) * r, py(y) + Math.sin(a) * r);  // the heading: a stroke outside the body
    g.lineTo(px(x) + Math.cos(a) * r * 1.8, py(y) + Math.sin(a) * r * 1.8);
  }

  function drawRobot(s, p) {
    const slot = view.match.slots[s];
    const r = Math.max(6, ROBOT_RADIUS * view.ppm);
    ctx.lineWidth = Math.max(1.5, r * 0.22);
    robotShape(ctx, p.x, p.y, p.h, r);
    ctx.fillStyle = p.fallen ? '#6c6c6c' : COLOR[slot.side];
    ctx.strokeStyle = p.fallen ? COLOR[slot.side] : '#ffffff';
    ctx.fill();
    ctx.stroke();
    if (view.selected === s || view.hover === s) {
      ctx.beginPath();
      ctx.arc(px(p.x), py(p.y), r + 4, 0, 2 * Math.PI);
      ctx.strokeStyle = view.selected === s ? '#ffe14d' : 'rgba(255, 255, 255, 0.6)';
      ctx.lineWidth = 2;
      ctx.stroke();
    }
    ctx.fillStyle = '#ffffff';
    ctx.font = 'bold ' + Math.round(r * 1.15) + 'px sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(String(slot.unum), px(p.x), py(p.y) + 0.5);
  }

  function drawBall(b) {
    const r = Math.max(4, BALL_RADIUS * view.ppm);
    if (b.z > 0.15) {  // in the air: its shadow below
      ctx.fillStyle = 'rgba(0, 0, 0, 0.35)';
      ctx.beginPath();
      ctx.arc(px(b.x), py(b.y), r, 0, 2 * Math.PI);
      ctx.fill();
    }
    const lift = b.z > 0.15 ? Math.min(b.z, 3) * view.ppm * 0.5 : 0;
    ctx.beginPath();
    ctx.arc(px(b.x), py(b.y) - lift, r, 0, 2 * Math.PI);
    ctx.fillStyle = '#ff9f1c';
    ctx.fill();
    ctx.strokeStyle = '#222';
    ctx.lineWidth = 1.5;
    ctx.stroke();
  }

  // The 2-sigma ellipse of the position (axis aligned: the log has the covariance's diagonal only).
  function ellipse(x, y, sx, sy, style) {
    ctx.beginPath();
    ctx.ellipse(px(x), py(y), Math.max(1, 2 * sx * view.ppm), Math.max(1, 2 * sy * view.ppm), 0, 0, 2 * Math.PI);
    ctx.strokeStyle = style;
    ctx.lineWidth = 1.5;
    ctx.setLineDash([5, 4]);
    ctx.stroke();
    ctx.setLineDash([]);
  }

  function drawBelief(s, truth, ball) {
    const b = beliefOf(s);
    if (!b || !b.logged) return;
    const side = view.match.slots[s].side;
    if (b.x !== null && b.y !== null) {
      if (truth) {
        ctx.beginPath();
        ctx.moveTo(px(truth.x), py(truth.y));
        ctx.lineTo(px(b.x), py(b.y));
        ctx.strokeStyle = '#ffe14d';
        ctx.lineWidth = 1.5;
        ctx.stroke();
      }
      if (b.sdX !== null && b.sdY !== null) ellipse(b.x, b.y, b.sdX, b.sdY, '#ffe14d');
      const r = Math.max(6, ROBOT_RADIUS * view.ppm);
      if (b.h !== null && b.sdH !== null) {  // heading uncertainty: a wedge of +-2 sigma
        const a = -b.h * Math.PI / 180, w = Math.min(Math.PI, 2 * b.sdH * Math.PI / 180);
        ctx.beginPath();
        ctx.moveTo(px(b.x), py(b.y));
        ctx.arc(px(b.x), py(b.y), r * 2.6, a - w, a + w);
        ctx.closePath();
        ctx.fillStyle = 'rgba(255, 225, 77, 0.18)';
        ctx.fill();
      }
      robotShape(ctx, b.x, b.y, b.h === null ? 0 : b.h, r);
      ctx.fillStyle = GHOST[side];
      ctx.strokeStyle = '#ffe14d';
      ctx.lineWidth = 1.5;
      ctx.setLineDash([3, 3]);
      ctx.fill();
      ctx.stroke();
      ctx.setLineDash([]);
    }
    if (b.ballX !== null && b.ballY !== null) {
      if (ball) {
        ctx.beginPath();
        ctx.moveTo(px(ball.x), py(ball.y));
        ctx.lineTo(px(b.ballX), py(b.ballY));
        ctx.strokeStyle = '#ffb55a';
        ctx.lineWidth = 1.2;
        ctx.stroke();
      }
      ctx.beginPath();
      ctx.arc(px(b.ballX), py(b.ballY), Math.max(4, BALL_RADIUS * view.ppm), 0, 2 * Math.PI);
      ctx.strokeStyle = '#ff9f1c';
      ctx.lineWidth = 2;
      ctx.setLineDash([3, 2]);
      ctx.stroke();
      ctx.setLineDash([]);
    }
  }

  function heatColor(u) {  // 0..1 -> transparent blue .. opaque yellow-red
    const r = Math.round(255 * Math.min(1, 2 * u)), gr = Math.round(255 * Math.min(1, 2 * (1 - u)) * u * 1.6);
    return 'rgba(' + r + ',' + Math.min(255, gr + 40) + ',' + Math.round(200 * (1 - u)) + ',' + (0.25 + 0.6 * u) + ')';
  }

  function drawHeatmap() {
    const h = view.heat;
    for (let j = 0; j < h.ny; ++j) {
      for (let i = 0; i < h.nx; ++i) {
        const c = h.counts[j * h.nx + i];
        if (!c) continue;
        ctx.fillStyle = heatColor(Math.sqrt(c / h.max));
        ctx.fillRect(px(-VIEW_W / 2 + i * h.cell), py(VIEW_H / 2 - j * h.cell), h.cell * view.ppm + 0.5,
          h.cell * view.ppm + 0.5);
      }
    }
  }

  function draw() {
    const dpr = window.devicePixelRatio || 1;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(view.fieldImage, 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const m = view.match;
    if (!m || m.frames === 0) return;
    if (view.heat) {
      drawHeatmap();
      return;
    }
    const ball = ballAt();
    const poses = m.slots.map((_, s) => pose(s));
    if (view.selected !== null && view.showBeliefs) drawBelief(view.selected, poses[view.selected], ball);
    poses.forEach((p, s) => p && drawRobot(s, p));
    if (ball) drawBall(ball);
  }

  // ---- scoreboard, details, timeline ----
  function fmtClock(s) {
    if (!(s >= 0)) return '--:--.-';
    const m = Math.floor(s / 60), r = s - 60 * m;
    return String(m).padStart(2, '0') + ':' + r.toFixed(1).padStart(4, '0');
  }
  const fmt = (v, d) => v === null || v === undefined ? '-' : v.toFixed(d);
  const wrapDeg = (a) => ((a + 180) % 360 + 360) % 360 - 180;

  function updateText() {
    const m = view.match, f = view.frame;
    const score = changeAt(m.scores, view.time) || [0, 0, 0];
    const mode = changeAt(m.modes, view.time);
    $('score').textContent = score[1] + ' : ' + score[2];
    $('mode').textContent = mode ? mode[1] : '-';
    $('clock').textContent = fmtClock(m.gameTime[f] / 100);
    $('time').textContent = 't ' + (view.time).toFixed(2) + ' s \u00b7 frame ' + (f + 1) + '/' + m.frames;
    $('play').textContent = view.playing ? 'Pause' : 'Play';
    if (Number(scrub.value) !== f) scrub.value = String(f);
    document.body.dataset.frame = String(f);
    document.body.dataset.time = view.time.toFixed(2);
    document.body.dataset.playing = String(view.playing);
    document.body.dataset.speed = String(view.speed);
    updateDetails();
  }

  function robotLines(s) {
    const slot = view.match.slots[s], p = pose(s), b = beliefOf(s);
    const rows = [['team', (view.match.teams[slot.side] || slot.side) + ' (' + slot.side + ')'],
      ['number', String(slot.unum)], ['type', String(slot.type)]];
    if (!p) {
      rows.push(['state', 'not on the field']);
      return rows;
    }
    rows.push(['position', p.x.toFixed(2) + ', ' + p.y.toFixed(2) + ' m'], ['heading', p.h.toFixed(1) + '\u00b0'],
      ['fallen', p.fallen ? 'yes' : 'no'], ['behavior', b && b.behavior ? b.behavior : 'not logged']);
    if (b && b.logged) {
      rows.push(['belief', b.x === null ? 'no fix yet' : b.x.toFixed(2) + ', ' + b.y.toFixed(2) + ' m, ' +
        fmt(b.h, 1) + '\u00b0']);
      if (b.sdX !== null) rows.push(['belief sd', fmt(b.sdX, 2) + ', ' + fmt(b.sdY, 2) + ' m, ' + fmt(b.sdH, 1) + '\u00b0']);
      if (b.x !== null) rows.push(['pose error', Math.hypot(b.x - p.x, b.y - p.y).toFixed(2) + ' m, ' +
        (b.h === null ? '-' : Math.abs(wrapDeg(b.h - p.h)).toFixed(1)) + '\u00b0']);
      const ball = ballAt();
      if (b.ballX !== null && ball) rows.push(['ball error', Math.hypot(b.ballX - ball.x, b.ballY - ball.y).toFixed(2) +
        ' m, seen ' + (b.ballAge === null ? 'never' : b.ballAge.toFixed(2) + ' s ago')]);
      else rows.push(['ball belief', 'unknown']);
      rows.push(['believes fallen', b.fallen ? 'yes' : 'no']);
    } else if (b) {
      rows.push(['belief', 'no line at this time']);
    } else {
      rows.push(['belief', 'no belief log']);
    }
    return rows;
  }

  function updateDetails() {
    const s = view.selected;
    if (s === null) {
      $('details-title').textContent = 'No robot selected';
      return;
    }
    const slot = view.match.slots[s];
    $('details-title').textContent = slot.side + ' ' + slot.unum;
    const table = document.createElement('table');
    for (const [k, v] of robotLines(s)) {
      const tr = table.insertRow();
      tr.insertCell().textContent = k;
      tr.insertCell().textContent = v;
    }
    $('details-body').replaceChildren(table);
  }

  function drawMarks() {
    const m = view.match;
    const g = marks.getContext('2d'), w = marks.width, h = marks.height;
    g.clearRect(0, 0, w, h);
    if (!m || m.frames < 2) return;
    const t0 = m.t[0], t1 = m.t[m.frames - 1];
    // the range input's thumb travels a little inside its box; the marks follow that
    const inset = 8 * (window.devicePixelRatio || 1);
    const xOf = (c) => inset + (w - 2 * inset) * (c - t0) / Math.max(1, t1 - t0);
    for (const [c, mode] of m.modes) {
      g.fillStyle = mode === 'PlayOn' ? '#4caf50' : mode.startsWith('Goal') ? '#ffe14d' : '#8fa3c0';
      g.fillRect(xOf(c) - 1, h * 0.45, 2, h * 0.55);
    }
    for (let i = 1; i < m.scores.length; ++i) {
      g.fillStyle = '#ffe14d';
      g.beginPath();
      const x = xOf(m.scores[i][0]);
      g.moveTo(x, h);
      g.lineTo(x - h * 0.45, 0);
      g.lineTo(x + h * 0.45, 0);
      g.fill();
    }
  }

  // ---- control ----
  function seek(time) {
    const m = view.match;
    view.time = Math.min(Math.max(time, m.t[0] / 100), m.t[m.frames - 1] / 100);
    view.frame = frameOf(view.time);
    view.dirty = true;
  }
  function step(n) {
    const m = view.match;
    view.playing = false;
    seek(m.t[Math.min(Math.max(view.frame + n, 0), m.frames - 1)] / 100);
  }
  function setSpeed(v) {
    view.speed = v;
    $('speed').value = String(v);
    view.dirty = true;
  }
  function changeSpeed(d) {
    const i = SPEEDS.indexOf(view.speed);
    setSpeed(SPEEDS[Math.min(Math.max((i < 0 ? 2 : i) + d, 0), SPEEDS.length - 1)]);
  }
  function togglePlay() {
    const m = view.match;
    if (!view.playing && view.frame >= m.frames - 1) seek(m.t[0] / 100);
    view.playing = !view.playing;
    view.lastTick = null;
    view.dirty = true;
  }
  function nextChange(list) {
    const now = centis(view.time);
    const next = list.find((c, i) => c[0] > now && (list !== view.match.scores || i > 0));
    if (next) {
      view.playing = false;
      seek(next[0] / 100);
    }
  }

  function robotAt(cx, cy) {
    if (!view.match || view.match.frames === 0 || view.heat) return null;
    const x = fieldX(cx), y = fieldY(cy);
    let best = null, bestD = Math.max(ROBOT_RADIUS * 1.6, 8 / view.ppm);
    view.match.slots.forEach((_, s) => {
      const p = pose(s);
      if (!p) return;
      const d = Math.hypot(p.x - x, p.y - y);
      if (d < bestD) {
        best = s;
        bestD = d;
      }
    });
    return best;
  }

  function flush() {
    if (!view.dirty || !view.match || view.match.frames === 0) return;
    view.dirty = false;
    draw();
    updateText();
  }
  const act = (fn) => (...args) => {
    fn(...args);
    flush();
  };

  function wire() {
    // Buttons take no focus from the mouse, so that space after a click toggles play once, not twice.
    for (const b of document.querySelectorAll('button')) b.addEventListener('mousedown', (e) => e.preventDefault());
    const ready = (fn) => () => view.match && view.match.frames && fn();
    $('play').addEventListener('click', act(ready(togglePlay)));
    $('step-back').addEventListener('click', act(ready(() => step(-1))));
    $('step-forward').addEventListener('click', act(ready(() => step(1))));
    $('speed').addEventListener('change', act((e) => setSpeed(Number(e.target.value))));
    $('show-beliefs').addEventListener('change', act((e) => {
      view.showBeliefs = e.target.checked;
      view.dirty = true;
    }));
    scrub.addEventListener('input', act(() => view.match && view.match.frames && seek(view.match.t[Number(scrub.value)] / 100)));
    canvas.addEventListener('mousemove', (e) => {
      const r = canvas.getBoundingClientRect();
      const s = robotAt(e.clientX - r.left, e.clientY - r.top);
      if (s !== view.hover) view.dirty = true;
      view.hover = s;
      if (s === null) {
        tooltip.hidden = true;
        return;
      }
      tooltip.textContent = robotLines(s).map(([k, v]) => k + ': ' + v).join('\n');
      tooltip.hidden = false;
      const stage = $('stage').getBoundingClientRect();
      tooltip.style.left = (e.clientX - stage.left + 14) + 'px';
      tooltip.style.top = (e.clientY - stage.top + 14) + 'px';
    });
    canvas.addEventListener('mouseleave', () => {
      tooltip.hidden = true;
      view.hover = null;
      view.dirty = true;
    });
    canvas.addEventListener('click', act((e) => {
      const r = canvas.getBoundingClientRect();
      view.selected = robotAt(e.clientX - r.left, e.clientY - r.top);
      view.dirty = true;
    }));
    document.addEventListener('keydown', (e) => {
      if (e.ctrlKey || e.metaKey || e.altKey || !view.match || view.match.frames === 0) return;
      const m = view.match;
      const keys = {
        ' ': togglePlay, 'k': togglePlay,
        'ArrowLeft': () => e.shiftKey ? seek(view.time - 5) : step(-1),
        'ArrowRight': () => e.shiftKey ? seek(view.time + 5) : step(1),
        ',': () => step(-1), '.': () => step(1),
        '+': () => changeSpeed(1), '=': () => changeSpeed(1), ']': () => changeSpeed(1),
        '-': () => changeSpeed(-1), '[': () => changeSpeed(-1),
        'Home': () => seek(m.t[0] / 100), 'End': () => seek(m.t[m.frames - 1] / 100),
        'g': () => nextChange(m.scores), 'm': () => nextChange(m.modes),
        'b': () => {
          view.showBeliefs = !view.showBeliefs;
          $('show-beliefs').checked = view.showBeliefs;
          view.dirty = true;
        },
        'Escape': () => {
          view.selected = null;
          view.dirty = true;
        },
      };
      const action = keys[e.key];
      if (!action) return;
      e.preventDefault();
      action();
      flush();
    });
    window.addEventListener('resize', resize);
  }

  function tick(now) {
    const m = view.match;
    if (view.playing) {
      if (view.lastTick !== null) {
        const dt = Math.min(0.25, (now - view.lastTick) / 1000);
        seek(view.time + dt * view.speed);
        if (view.frame >= m.frames - 1) view.playing = false;
      }
      view.lastTick = now;
      view.dirty = true;
    }
    if (view.dirty) {
      view.dirty = false;
      draw();
      updateText();
    }
    requestAnimationFrame(tick);
  }

  function buildHeatmap(team) {
    const m = view.match;
    let side = team === 'left' || team === 'right' ? team : null;
    for (const s of ['left', 'right']) if (!side && m.teams[s] === team) side = s;
    if (!side) throw new Error('no team "' + team + '" in this match (teams: ' +
      (Object.entries(m.teams).map(([s, n]) => n + ' (' + s + ')').join(', ') || 'none') + ')');
    const cell = 0.5, nx = Math.ceil(VIEW_W / cell), ny = Math.ceil(VIEW_H / cell);
    const counts = new Uint32Array(nx * ny);
    let max = 0, samples = 0;
    m.slots.forEach((slot, s) => {
      if (slot.side !== side) return;
      for (let f = 0; f < m.frames; ++f) {
        if (!present(s, f)) continue;
        const p = rawPose(s, f);
        const i = Math.floor((p.x + VIEW_W / 2) / cell), j = Math.floor((VIEW_H / 2 - p.y) / cell);
        if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
        max = Math.max(max, ++counts[j * nx + i]);
        ++samples;
      }
    });
    $('heatmap-title').textContent = 'where ' + (m.teams[side] || side) + ' (' + side + ') stood: ' + samples +
      ' robot positions over ' + m.frames + ' frames';
    $('heatmap-title').hidden = false;
    return { cell, nx, ny, counts, max: Math.max(1, max) };
  }

  function start() {
    const params = new URLSearchParams(location.hash.slice(1));
    view.shot = params.has('shot');
    if (view.shot) document.body.classList.add('shot');
    wire();
    let m;
    try {
      m = load();
    } catch (e) {
      showMessage('error', e.message);
      view.match = null;
      resize();
      draw();
      document.body.dataset.ready = 'error';
      return;
    }
    view.match = m;
    document.title = (m.teams.left || 'left') + ' vs ' + (m.teams.right || 'right') + ' \u2014 ' + m.source;
    $('team-left').textContent = m.teams.left || 'left';
    $('team-right').textContent = m.teams.right || 'right';
    if (m.problems.length) showMessage('warning', 'Problems in the logs:\n' + m.problems.join('\n'));
    if (m.frames === 0) {
      showMessage('error', 'The game log ' + m.source + ' holds no cycle that could be read.' +
        (m.problems.length ? '\n' + m.problems.join('\n') : ''));
      resize();
      draw();
      document.body.dataset.ready = 'error';
      return;
    }
    scrub.max = String(m.frames - 1);
    seek(m.t[0] / 100);
    if (params.has('t')) seek(Number(params.get('t')));
    if (params.has('speed') && SPEEDS.includes(Number(params.get('speed')))) setSpeed(Number(params.get('speed')));
    if (params.has('select')) {
      const s = m.slots.findIndex((slot) => slotKey(slot) === params.get('select'));
      if (s < 0) showMessage('warning', 'no robot ' + params.get('select') + ' in this match');
      else view.selected = s;
    }
    if (params.has('heatmap')) {
      try {
        view.heat = buildHeatmap(params.get('heatmap'));
        seek(m.t[m.frames - 1] / 100);  // the final score above the picture
      } catch (e) {
        showMessage('error', e.message);
      }
    }
    if (params.has('play')) view.playing = true;
    resize();
    draw();
    updateText();
    document.body.dataset.ready = 'yes';
    requestAnimationFrame(tick);  // also for a still picture: headless Chromium shows the canvas once a frame ran
  }

  window.roostView = {
    state: () => ({ time: view.time, frame: view.frame, playing: view.playing, speed: view.speed,
      selected: view.selected, ppm: view.ppm }),
    seek: (t) => { seek(t); },
  };
  start();
})();
