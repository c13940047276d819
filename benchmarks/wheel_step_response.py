"""Step response of one wheel's speed loop on robot-sim's model of the thesis robot.

Runs build/host/wheel-step for the default gains (the thesis's P=8, I=0.1, D=0.1 on motor
rad/s, converted) and for the recommended ones (thesis form P=4, I=0.1, D=0.2), at the
thesis's manual speed (0.8 * 6 rad/s) and near the top speed, and prints one table.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

# thesis-form P, I, D; wheel-step converts them exactly as the firmware does
GAINS = {
    "default (thesis P=8 I=0.1 D=0.1)": (8.0, 0.1, 0.1),
    "recommended (P=4 I=0.1 D=0.2)": (4.0, 0.1, 0.2),
}


def run(exe: Path, pid: tuple[float, float, float], target: float) -> dict[str, str]:
    out = subprocess.run([str(exe), "--thesis-pid", *map(str, pid), "--target", str(target)],
                         capture_output=True, text=True, check=True).stdout
    return dict(item.split("=", 1) for item in out.split())


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--wheel-step", type=Path, default=ROOT / "build" / "host" / "wheel-step")
    args = ap.parse_args()
    print(f"{'gains':34} {'target':>7} {'rise 10-90':>10} {'overshoot':>9} {'ss error':>8} "
          f"{'ripple':>7} {'settle 2%':>9}")
    ok = True
    for name, pid in GAINS.items():
        for target in (4.8, 12.0):
            r = run(args.wheel_step, pid, target)
            ok &= float(r["steady_error_pct"]) <= 2.0
            print(f"{name:34} {target:>5.1f}/s {float(r['rise_s']):>9.3f}s "
                  f"{float(r['overshoot_pct']):>8.1f}% "
                  f"{float(r['steady_error_pct']):>7.2f}% {float(r['ripple_pct']):>6.1f}% "
                  f"{float(r['settle_s']):>8.2f}s")
    print("(one wheel on robot-sim's motor model: 16.8 V pack, 2 V L298N drop, 1:50 gear, 14-pulse "
          "encoder, 100 ms period, 30 rad/s^2 setpoint ramp)")
    print(f"target steady-state error <= 2 % for every gain set and speed: {'met' if ok else 'MISSED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
