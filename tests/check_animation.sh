#!/usr/bin/env bash
# Solves the paper's problem (a short search), animates the run, and checks motion.gif: it exists,
# decodes (PIL), has the documented number of frames (apps/ocp_group_plot.py: clamp(ceil(20 t_f) + 1,
# 2, 60)) and stays below 2 MB; motion.mp4 too when ffmpeg is on PATH.
set -euo pipefail
src=$1 work=$2
python=${OCP_PYTHON:-/usr/bin/python3}
rm -rf "$work" && mkdir -p "$work"
"$OCP_GROUP_EXE" --method direct --generations 8 --starts 2 --quiet --out "$work/run" "$src/data/paper_two_robots.yaml" >/dev/null
"$python" "$src/apps/ocp_group_plot.py" "$work/run" --animate
"$python" - "$work/run" <<'PY'
import csv, math, os, sys
from PIL import Image
run = sys.argv[1]
gif = os.path.join(run, "motion.gif")
with open(os.path.join(run, "trajectory.csv")) as f:
    rows = list(csv.reader(f))
t_f = float(rows[-1][0])
expected = max(2, min(60, math.ceil(20 * t_f) + 1))
size = os.path.getsize(gif)
with Image.open(gif) as im:
    assert im.format == "GIF", im.format
    frames = 0
    for i in range(im.n_frames):  # every frame decodes
        im.seek(i)
        im.convert("RGB").getbbox()
        frames += 1
assert frames == expected, f"{frames} frames, expected {expected} for t_f = {t_f}"
assert size < 2_000_000, f"motion.gif is {size} bytes"
print(f"motion.gif: {frames} frames, {size} bytes, t_f = {t_f:.4f}")
PY
if command -v ffmpeg >/dev/null; then
  [[ -s "$work/run/motion.mp4" ]] || { echo "missing motion.mp4 although ffmpeg is present"; exit 1; }
  if command -v ffprobe >/dev/null; then
    n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$work/run/motion.mp4")
    frames=$("$python" -c "from PIL import Image; print(Image.open('$work/run/motion.gif').n_frames)")
    [[ "$n" == "$frames" ]] || { echo "motion.mp4 has $n frames, motion.gif $frames"; exit 1; }
  fi
  echo "motion.mp4: ok"
fi
ls "$work"/run/.motion.tmp.* >/dev/null 2>&1 && { echo "a temporary file was left"; exit 1; }
echo "animation: ok"
