#!/usr/bin/env python3
"""Kicks at fixed dx and dy: a table of the distance against dx (columns) for each leg, type and dy (rows).

Each cell is one kick of bench_motion_kick with the ball fixed (ROOST_KICK_DX_MM / ROOST_KICK_DY_MM, seed 1
for the yaw), the scripts read from --conf (ROOST_TRIAL_CONF; default the bench's conf/). A "!" marks a kick
that fell, was not up at the end, fouled or went more than 15 deg off. Session 9 (docs/motion.md, "Kick
series (session 9)") used it to see where the short kicks lie and how much the bench's dx window
(0.125-0.15 m) has to spare:

  tools/train/kick_grid.py --bench build-kick/bin/bench_motion_kick --combos 0:0,0:2,0:4 \
      --dx 116:164:2 --dy=-12,0,12
"""

import argparse
import os
import re
import subprocess
import sys

KICK_RE = re.compile(r"^(left|right) type (\d+) seed \d+ dx \S+ dy \S+: ([\d.]+) m, ([+-][\d.]+) deg, "
                     r"ball [\d.]+ m/s(, FELL)?(, NOT UP)?, (\d+) fouls")


def kick(bench, conf, leg, kick_type, dx, dy):
    env = dict(os.environ, ROOST_TRIAL_N="1", ROOST_TRIAL_TRACE="1", ROOST_KICK_DX_MM=str(dx),
               ROOST_KICK_DY_MM=str(dy))
    if conf:
        env["ROOST_TRIAL_CONF"] = conf
    out = subprocess.run([bench, f"--benchmark_filter=leg:{leg}/type:{kick_type}/"], env=env,
                         capture_output=True, text=True, timeout=600)
    for line in out.stderr.splitlines():
        m = KICK_RE.match(line)
        if m:
            bad = m.group(5) or m.group(6) or m.group(7) != "0" or abs(float(m.group(4))) > 15
            return m.group(3) + ("!" if bad else "")
    raise RuntimeError("no kick in the bench's output:\n" + out.stderr[-2000:])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bench", required=True)
    ap.add_argument("--conf", help="a directory holding motions/ and gaits/")
    ap.add_argument("--combos", default="0:0", help="LEG:TYPE,... (leg 0 left, 1 right)")
    ap.add_argument("--dx", default="116:164:2", help="FIRST:LAST:STEP in mm")
    ap.add_argument("--dy", default="0", help="mm, comma-separated")
    args = ap.parse_args()
    first, last, step = (int(x) for x in args.dx.split(":"))
    dxs = list(range(first, last + 1, step))
    dys = [int(x) for x in args.dy.split(",")]
    print("%-14s" % "dx mm" + "".join("%7d" % dx for dx in dxs), flush=True)
    for combo in args.combos.split(","):
        leg, kick_type = (int(x) for x in combo.split(":"))
        for dy in dys:
            cells = [kick(args.bench, args.conf, leg, kick_type, dx, dy) for dx in dxs]
            label = "%s t%d dy%+d" % ("l" if leg == 0 else "r", kick_type, dy)
            print("%-14s" % label + "".join("%7s" % c for c in cells), flush=True)


if __name__ == "__main__":
    sys.exit(main())
