#!/usr/bin/env python3
"""Irregular obstacle fields for the default run's hard fallback (docs/results.md, "Hard constraints").

irregular_fields.py FIRST LAST DIR writes DIR/fieldNN.yaml for seeds FIRST..LAST-1: 4 differential-drive
robots crossing a 12 x 12 field between points near its rim, 6 circular obstacles (radius 0.6-1.5)
in its middle, d = 1, random headings; the file gives only the problem, as a user would.
"""
import math, random, sys

def gen(seed):
    rnd = random.Random(1000 + seed)
    d = 1.0
    obs = []
    while len(obs) < 6:
        c = (rnd.uniform(2.5, 9.5), rnd.uniform(2.5, 9.5)); r = rnd.uniform(0.6, 1.5)
        if all(math.hypot(c[0] - o[0][0], c[1] - o[0][1]) > r + o[1] + 0.6 for o in obs): obs.append((c, r))
    pts, robots = [], []
    while len(robots) < 4:
        a = rnd.uniform(0, 2 * math.pi)
        p = (6 + 6.5 * math.cos(a), 6 + 6.5 * math.sin(a))
        q = (6 - 6.5 * math.cos(a) + rnd.uniform(-1, 1), 6 - 6.5 * math.sin(a) + rnd.uniform(-1, 1))
        if any(math.hypot(p[0] - s[0], p[1] - s[1]) < d + 0.5 or math.hypot(q[0] - s[0], q[1] - s[1]) < d + 0.5 for s in pts):
            continue
        if any(math.hypot(x[0] - o[0][0], x[1] - o[0][1]) < o[1] + 0.5 for x in (p, q) for o in obs): continue
        pts += [p, q]
        robots.append((p, q, rnd.uniform(-math.pi, math.pi), rnd.uniform(-math.pi, math.pi)))
    out = ["robots:"]
    for i, (p, q, a, b) in enumerate(robots):
        out += [f"  - name: r{i+1}", "    model: differential_drive", f"    initial: [{p[0]:.3f}, {p[1]:.3f}, {a:.3f}]",
                f"    target: [{q[0]:.3f}, {q[1]:.3f}, {b:.3f}]", "    control_lower: [-10, -10]", "    control_upper: [10, 10]"]
    out.append("obstacles:")
    for c, r in obs: out.append(f"  - {{center: [{c[0]:.3f}, {c[1]:.3f}], radius: {r:.3f}}}")
    out += [f"min_distance: {d}", "epsilon: 0.01", "epsilon0: 0.1", "weights: {a: 2, b: 2, c: 1}", "objective: time"]
    return "\n".join(out) + "\n"

for s in range(int(sys.argv[1]), int(sys.argv[2])):
    open(f"{sys.argv[3]}/field{s:02d}.yaml", "w").write(gen(s))
