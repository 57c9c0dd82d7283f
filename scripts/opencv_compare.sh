#!/usr/bin/env bash
# The model against OpenCV's cornerHarris on the same image (the bundled
# camera resized, 640 x 480 unless told), one thread each, in one run;
# prints both and the ratio.
#
# Installs opencv-python-headless and numpy into target/opencv-venv (PyPI).
# OpenCV computes less than the model: cornerHarris(img_f32, 3, 3, 0.0625)
# gives the response map only (no threshold, no non-maximal suppression).
# usage: scripts/opencv_compare.sh [FRAMES [WxH]]   (default 200 640x480)
set -euo pipefail
cd "$(dirname "$0")/.."
FRAMES=${1:-200}
SIZE=${2:-640x480}
VENV=target/opencv-venv
if [ ! -x "$VENV/bin/python" ] || ! "$VENV/bin/python" -c "import cv2" 2>/dev/null; then
    python3 -m venv "$VENV"
    "$VENV/bin/pip" install -q opencv-python-headless numpy
fi
cargo build --release -q
IMG=target/bench-$SIZE.png
model=$(target/release/harris-hdl bench --engine model --size "$SIZE" --frames "$FRAMES" --json --save-image "$IMG" --force)
# numpy's OpenBLAS settings are irrelevant to cv2.cornerHarris; one thread for OpenCV.
"$VENV/bin/python" - "$IMG" "$FRAMES" "$model" <<'PY'
import json, sys, time
import cv2, numpy as np
path, frames, model = sys.argv[1], int(sys.argv[2]), json.loads(sys.argv[3])
cv2.setNumThreads(1)
img = cv2.imread(path, cv2.IMREAD_GRAYSCALE).astype(np.float32)
cv2.cornerHarris(img, 3, 3, 0.0625)  # warm-up
best = float("inf")
for _ in range(5):
    t0 = time.perf_counter()
    for _ in range(frames):
        cv2.cornerHarris(img, 3, 3, 0.0625)
    best = min(best, (time.perf_counter() - t0) / frames)
cv_mpix = img.size / best / 1e6
print(f"{img.shape[1]} x {img.shape[0]}: OpenCV {cv2.__version__} cornerHarris, 1 thread: {best * 1e3:.3f} ms/frame, {cv_mpix:.1f} Mpixel/s")
print(f"harris-hdl model, conventional, 1 thread: {model['seconds'] / model['frames'] * 1e3:.3f} ms/frame, {model['mpix_per_s']:.1f} Mpixel/s")
print(f"ratio model / OpenCV: {model['mpix_per_s'] / cv_mpix:.2f}")
PY
