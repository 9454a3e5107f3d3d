#!/usr/bin/env bash
# Runs ocp_group on the paper's direct vector, turns the run into figures, and checks the PNGs.
set -euo pipefail
src=$1 work=$2
python=${OCP_PYTHON:-/usr/bin/python3}
rm -rf "$work" && mkdir -p "$work"
q="15.0129,17.4687,17.6772,2.2532,12.5488,9.0041,0.3886,19.9999,19.3899,19.01849,-8.8472,-15.2669,10.5164,19.9044,16.5724,18.0328,17.5597,18.3563,16.8607,8.2100,-18.7127,4.3724,-8.9377,-0.7936,10.6309,18.9660,18.4597,18.9742,17.2781,14.6362,18.4152,-13.7367,-2.8521,17.0837,18.1753,17.5278,9.4618,19.5178,17.6007,11.3479,-0.6898,-5.4015,19.9215,9.6850,0.6628"
"$OCP_GROUP_EXE" --method direct --evaluate "$q" --out "$work/run" "$src/data/paper_two_robots.yaml" >/dev/null
"$python" "$src/apps/ocp_group_plot.py" "$work/run"
for f in trajectories.png controls.png control_r1_u1.png control_r1_u2.png control_r2_u1.png control_r2_u2.png; do
  [[ -s "$work/run/$f" ]] || { echo "missing $f"; exit 1; }
  [[ "$(head -c 8 "$work/run/$f" | od -An -tx1 | tr -d ' \n')" == "89504e470d0a1a0a" ]] || { echo "$f is not a PNG"; exit 1; }
done
echo "figures: ok"
