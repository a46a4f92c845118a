#!/usr/bin/env python3
"""A (1+1) evolution strategy over kick_left's angles and waits, scored on bench_motion_kick's own series.

Each candidate is written as DIR/motions/kick_left.mot (or kick_left_typeT.mot) in a scratch copy of conf/,
and bench_motion_kick plays it (ROOST_TRIAL_CONF=DIR) exactly as the reported series does: the ball spread
of the bench (dx 0.125-0.15 m, dy +-0.015 m, yaw +-3 deg), roost-server's self-collision foul judged, the
agent's gain 8, autoGetUp on. It trains on seeds SEED0+1 .. SEED0+N (default 100 + 1..10), which the
reported series (seeds 1..20) does not use.

Score of a candidate: per kick, the distance along the heading (0 if more than 15 deg off; with --max-deg D
less than 15, scaled down linearly from 1 at D to 0 at 20 deg off), minus 3 for a
fall, 3 for not being up at the end, 1.5 for a self-collision foul; the score is 0.7 * mean + 0.3 * worst.
With --robust F (session 8) the score weights the short kicks: 0.3 * mean + 0.7 * the 10th percentile of
the kick values, minus twice the mean shortfall below F m (max(0, F - v) per kick value v). --mix LEG:TYPE:N,... trains on several legs and robot types at once (the training kicks are
then the union; the reported legs and types are 0 / 1 and 0, 2, 4). --n, --seed0 as before, per entry.
--grid LEG:TYPE:DX:DY,... instead trains on single kicks with the ball fixed at dx, dy mm (ROOST_KICK_DX_MM /
_DY_MM; seeds SEED0+1, +2, ... for the yaw): the distance depends mostly on dx (session 8: 4.2 m at 0.13,
3.8 m at 0.15 m, dy +-15 mm changes it by 0.03 m), so a few points across the bench's dx range stand for
the spread; the first 3 points are the screen.
A candidate first plays the first 4 training kicks and goes on to the rest only if it is not clearly worse.
The script's waits must sum to at most 2.85 s (the kick skill gives up after 2.9 s).

  tools/train/kick_search.py --bench build-kick/bin/bench_motion_kick --type 0 --evals 600 --out /tmp/ks
"""

import argparse
import math
import os
import random
import re
import shutil
import subprocess
import sys
import time

# name: (start, lo, hi). The start is session 3's kick_left, arms at the stand's -80. The shoulders (la, ra:
# aj1) stay above -85: at -90 the lower arms reach the thighs (src/motion/posture.cpp).
PARAMS = {
    "w0": (0.3, 0.05, 0.3),
    "roll": (21, 10, 30), "wB": (0.46, 0.3, 0.6),
    "h1": (34.8, 0, 70), "k1": (-82.4, -125, -30), "a1": (36.2, -20, 75), "wC": (0.38, 0.1, 0.5),
    "h2": (10.3, -25, 50), "k2": (-109.7, -130, -40), "a2": (73.1, -20, 75),
    "sh2": (41, -10, 70), "sk2": (-49.6, -110, -10), "sa2": (27.1, -20, 60),
    "la2": (-80, -85, 30), "ra2": (-80, -85, 30), "wD": (0.21, 0.08, 0.4),
    "h3": (100, 40, 100), "k3": (-13.6, -80, 0), "a3": (7.6, -45, 60),
    "sh3": (21.2, -20, 70), "sk3": (-49.6, -110, -10), "sa3": (31.2, -20, 60), "sr3": (21, 5, 30),
    "la3": (-80, -85, 30), "ra3": (-80, -85, 30), "wE": (0.15, 0.06, 0.3),
    # --extended: the kicking leg's hip roll during the kick, and a line before the kick in which the support
    # leg alone starts the throw (sh3, sk3, sa3 at full speed) for wP s (none while wP < 0.02).
    "kr3": (21, 5, 35), "wP": (0, 0, 0.12),
    "wF": (0.5, 0.2, 0.8), "wG": (0.6, 0.2, 0.8),
}
WAITS = ["w0", "wB", "wC", "wD", "wP", "wE", "wF", "wG"]
EXTENDED = ["kr3", "wP"]
MAX_WAIT_SUM = 2.85
FAST = 351.77


def script(p, name):
    f = lambda v: f"{v:.1f}"
    lines = [
        f"# {name}: written by tools/train/kick_search.py (docs/motion.md, 'Kick series').",
        f"posture=stand wait={p['w0']:.2f}",
        f"llj2={f(p['roll'])} rlj2={f(p['roll'])} llj6={f(-p['roll'])} rlj6={f(-p['roll'])} "
        f"wait={p['wB']:.2f} min={min(0.3, p['wB']):.2f}",
        f"llj3={f(p['h1'])} llj4={f(p['k1'])} llj5={f(p['a1'])} wait={p['wC']:.2f}",
        f"llj3={f(p['h2'])} llj4={f(p['k2'])} llj5={f(p['a2'])} rlj3={f(p['sh2'])} rlj4={f(p['sk2'])} "
        f"rlj5={f(p['sa2'])} laj1={f(p['la2'])} raj1={f(p['ra2'])} wait={p['wD']:.2f}",
    ] + ([
        f"rlj3={f(p['sh3'])}@{FAST} rlj4={f(p['sk3'])}@{FAST} rlj5={f(p['sa3'])}@{FAST} "
        f"wait={p['wP']:.2f} min={p['wP']:.2f}"] if p["wP"] >= 0.02 else []) + [
        f"llj3={f(p['h3'])}@{FAST} llj4={f(p['k3'])}@{FAST} llj5={f(p['a3'])}@{FAST} "
        + (f"llj2={f(p['kr3'])} " if abs(p["kr3"] - p["roll"]) > 0.05 else "") +
        f"rlj3={f(p['sh3'])}@{FAST} rlj4={f(p['sk3'])}@{FAST} rlj5={f(p['sa3'])}@{FAST} "
        f"rlj2={f(p['sr3'])} rlj6={f(-p['sr3'])} laj1={f(p['la3'])}@{FAST} raj1={f(p['ra3'])}@{FAST} "
        f"wait={p['wE']:.2f} min={p['wE']:.2f}",
        f"llj3=25 llj4=-50 llj5=25 rlj3=25 rlj4=-50 rlj5=25 laj1=-80 raj1=-80 wait={p['wF']:.2f}",
        f"posture=stand wait={p['wG']:.2f}",
    ]
    return "\n".join(lines) + "\n"


KICK_RE = re.compile(r"^(left|right) type \d+ seed (\d+) dx \S+ dy \S+: ([\d.]+) m, ([+-][\d.]+) deg, "
                     r"ball ([\d.]+) m/s(, FELL)?(, NOT UP)?, (\d+) fouls")


def run(bench, conf, kick_type, leg, seed0, n, env_extra=None):
    env = dict(os.environ, ROOST_TRIAL_CONF=conf, ROOST_TRIAL_N=str(n), ROOST_TRIAL_SEED0=str(seed0),
               ROOST_TRIAL_TRACE="1")
    env.update(env_extra or {})
    out = subprocess.run([bench, f"--benchmark_filter=leg:{leg}/type:{kick_type}/"], env=env,
                         capture_output=True, text=True, timeout=600)
    kicks = []
    for line in out.stderr.splitlines():
        m = KICK_RE.match(line)
        if m:
            d, deg = float(m.group(3)), float(m.group(4))
            kicks.append(dict(d=d, deg=deg, along=d * math.cos(math.radians(deg)), ball=float(m.group(5)),
                              fell=bool(m.group(6)), notup=bool(m.group(7)), fouls=int(m.group(8))))
    if len(kicks) != n:
        raise RuntimeError("bench gave %d kicks of %d:\n%s" % (len(kicks), n, out.stderr[-2000:]))
    return kicks


MAX_DEG = 15.0  # --max-deg D: a kick more than D off the heading counts less, linearly to 0 at 20 deg


def kick_value(k):
    off = abs(k["deg"])
    v = 0.0 if off > 15 else k["along"] * (1 - max(0.0, off - MAX_DEG) / (20 - MAX_DEG))
    return v - 3 * k["fell"] - 3 * k["notup"] - 1.5 * (k["fouls"] > 0)


ROBUST = 0.0  # --robust F: above


def score(kicks):
    vals = [kick_value(k) for k in kicks]
    if not ROBUST:
        return 0.7 * sum(vals) / len(vals) + 0.3 * min(vals)
    srt = sorted(vals)
    p10 = srt[int(0.1 * (len(srt) - 1))]
    return 0.3 * sum(vals) / len(vals) + 0.7 * p10 - 2 * sum(max(0.0, ROBUST - v) for v in vals) / len(vals)


def clamp_params(p):
    for k, (_, lo, hi) in PARAMS.items():
        p[k] = min(hi, max(lo, p[k]))
    total = sum(p[w] for w in WAITS)
    if total > MAX_WAIT_SUM:  # shorten the settling waits first
        excess = total - MAX_WAIT_SUM
        for w in ["wG", "wF", "w0", "wB", "wC"]:
            cut = min(excess, p[w] - PARAMS[w][1])
            p[w] -= cut
            excess -= cut
    return p


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bench", required=True)
    ap.add_argument("--type", type=int, default=0)
    ap.add_argument("--evals", type=int, default=500)
    ap.add_argument("--out", required=True)
    ap.add_argument("--seed0", type=int, default=100)
    ap.add_argument("--n", type=int, default=10)
    ap.add_argument("--start", help="a file of 'name value' lines to start from")
    ap.add_argument("--sigma", type=float, default=0.12, help="start step, as a fraction of each range")
    ap.add_argument("--rng", type=int, default=1)
    ap.add_argument("--extended", action="store_true", help="also search kr3 and wP (above)")
    ap.add_argument("--deadline", type=float, default=0, help="stop at this Unix time")
    ap.add_argument("--max-deg", type=float, default=15.0, help="kicks further off count 0 m")
    ap.add_argument("--robust", type=float, default=0.0, help="the short-kick score (above), its floor in m")
    ap.add_argument("--mix", help="LEG:TYPE:N,... train on these legs and types (N kicks each)")
    ap.add_argument("--grid", help="LEG:TYPE:DX:DY,... train on these single kicks (dx, dy in mm)")
    args = ap.parse_args()
    global MAX_DEG, ROBUST
    MAX_DEG = args.max_deg
    ROBUST = args.robust
    mix = [tuple(int(x) for x in e.split(":")) for e in args.mix.split(",")] if args.mix else [
        (0, args.type, args.n)]
    rnd = random.Random(args.rng)

    conf = os.path.join(args.out, "conf")
    src = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "conf")
    if not os.path.isdir(conf):
        os.makedirs(args.out, exist_ok=True)
        shutil.copytree(os.path.join(src, "motions"), os.path.join(conf, "motions"))
        shutil.copytree(os.path.join(src, "gaits"), os.path.join(conf, "gaits"))
    name = "kick_left" if args.type == 0 else f"kick_left_type{args.type}"
    path = os.path.join(conf, "motions", name + ".mot")

    best = {k: v[0] for k, v in PARAMS.items()}
    given = set()
    if args.start:
        for line in open(args.start):
            if line.strip():
                k, v = line.split()
                if k in best:
                    best[k] = float(v)
                    given.add(k)
    if "kr3" not in given:
        best["kr3"] = best["roll"]  # the kicking leg keeps the weight shift's roll
    if not args.extended:
        for k in EXTENDED:
            del PARAMS[k]
    clamp_params(best)

    grid = [tuple(int(x) for x in e.split(":")) for e in args.grid.split(",")] if args.grid else None

    def grid_kicks(points, first_index):
        out = []
        for i, (leg, t, dx, dy) in enumerate(points):
            out += run(args.bench, conf, t, leg, args.seed0 + first_index + i, 1,
                       dict(ROOST_KICK_DX_MM=str(dx), ROOST_KICK_DY_MM=str(dy)))
        return out

    def evaluate(p, screen):
        with open(path, "w") as fh:
            fh.write(script(p, name))
        if grid:
            first = grid_kicks(grid[:3], 0)
            if screen is not None and score(first) < screen:
                return score(first), first, False
            kicks = first + grid_kicks(grid[3:], 3)
            return score(kicks), kicks, True
        # The screen: the first 4 kicks of the first entry; then the rest of it and the other entries.
        leg0, type0, n0 = mix[0]
        first = run(args.bench, conf, type0, leg0, args.seed0, min(4, n0))
        if screen is not None and score(first) < screen:
            return score(first), first, False
        rest = run(args.bench, conf, type0, leg0, args.seed0 + 4, n0 - 4) if n0 > 4 else []
        for leg, t, n in mix[1:]:
            rest += run(args.bench, conf, t, leg, args.seed0, n)
        return score(first + rest), first + rest, True

    best_score, kicks, _ = evaluate(best, None)
    log = open(os.path.join(args.out, "log.txt"), "a")

    def report(i, s, ks, tag):
        d = sorted(k["d"] for k in ks)
        line = "%4d %s score %.3f median %.2f min %.2f falls %d notup %d fouls %d worst %.1f deg" % (
            i, tag, s, d[len(d) // 2], d[0], sum(k["fell"] for k in ks), sum(k["notup"] for k in ks),
            sum(k["fouls"] for k in ks), max(abs(k["deg"]) for k in ks))
        print(line, flush=True)
        log.write(line + "\n")
        log.flush()

    report(0, best_score, kicks, "start")
    sigma = args.sigma
    for i in range(1, args.evals + 1):
        if args.deadline and time.time() > args.deadline:
            break
        cand = dict(best)
        keys = list(PARAMS)
        chosen = rnd.sample(keys, rnd.randint(1, 6))
        for k in chosen:
            _, lo, hi = PARAMS[k]
            cand[k] += rnd.gauss(0, sigma * (hi - lo))
        clamp_params(cand)
        s, ks, full = evaluate(cand, best_score - 0.3)
        if full and s > best_score:
            best, best_score = cand, s
            sigma = min(0.3, sigma * 1.5)
            report(i, s, ks, "BEST")
            with open(os.path.join(args.out, "best.txt"), "w") as fh:
                for k, v in best.items():
                    fh.write(f"{k} {v:.4f}\n")
            with open(os.path.join(args.out, "best.mot"), "w") as fh:
                fh.write(script(best, name))
        else:
            sigma = max(0.02, sigma * 0.93)
            if i % 10 == 0:
                report(i, s, ks, "try(sigma %.3f)" % sigma)
    with open(path, "w") as fh:
        fh.write(script(best, name))


if __name__ == "__main__":
    sys.exit(main())
