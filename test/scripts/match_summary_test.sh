#!/usr/bin/env bash
# scripts/match --summary-of on a constructed game log: the falls, the stretches down over 10 s (listed with
# player, length and start), a team without falls, and the agents the server dropped for silence.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
python3 - "$dir/game.jsonl" <<'PY'
import json, sys
def agent(team, unum, z):
    return {"team": team, "name": "Roost" if team == "left" else "Other", "unum": unum, "type": 0,
            "pos": [0.0, 0.0, z], "quat": [1, 0, 0, 0], "fallen": z < 0.27}
with open(sys.argv[1], "w") as f:
    for i in range(0, 1500):          # 30 s at 50 cycles a second
        t = i * 0.02
        nine = 0.1 if 2.0 <= t < 13.5 else 0.35     # down 11.5 s from 2.0 s
        seven = 0.1 if 5.0 <= t < 8.0 else 0.35     # down 3 s
        c = {"t": round(t, 2), "game_time": round(t, 2), "mode": "PlayOn", "score": [0, 0],
             "ball": [5.0, 5.0, 0.042],
             "agents": [agent("left", 7, seven), agent("left", 9, nine), agent("right", 2, 0.35)]}
        f.write(json.dumps(c) + "\n")
PY
mkdir -p "$dir/run"
echo '[12:00:00.000] [roost-server] [info] agent 5 (127.0.0.1:40230, Other #2) left: no (syn) for 20000 ms in sync mode' \
  >"$dir/run/server.err"
out=$("$root/scripts/match" --summary-of "$dir/game.jsonl" "$dir/run")
echo "$out"
expect() { grep -qF -- "$1" <<<"$out" || { echo "FAILED: no line with: $1" >&2; exit 1; }; }
expect "falls (torso below 0.27 m): Roost 2, Other 0"
expect "longest time down, Roost: 11.5 s (#9); players down more than 10 s at a stretch: 1; stretches over 10 s: 1"
expect "  #9 down 11.5 s from 2.00 s"
expect "longest time down, Other: none (no fall); players down more than 10 s at a stretch: 0; stretches over 10 s: 0"
expect "agents dropped by the sync timeout (the match is not the same as a clean one): 1: Other #2"
if grep -qF "#7 down" <<<"$out"; then echo "FAILED: a 3 s stretch listed as over 10 s" >&2; exit 1; fi
echo "match summary: ok"
