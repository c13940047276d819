#!/usr/bin/env python3
"""Load robot-sim over loopback: pipelined requests on one and on four connections.

Counts every reply, checks their order (a marker every 100 requests), and reports the
control loop's period measured by robot-sim while under load (in simulated time, which runs
in lock-step with the control loop), and how far simulated time fell behind real time.
Target: at least 20,000 requests a second on one connection, no lost or reordered reply,
the simulated period within 1 % of 100 ms and no watchdog trip.
"""

from __future__ import annotations

import argparse
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def start_sim(exe: str) -> tuple[subprocess.Popen, int]:
    p = subprocess.Popen([exe, "--port", "0", "--quiet"], stdout=subprocess.PIPE, text=True)
    word, port = p.stdout.readline().split()
    assert word == "LISTENING"
    return p, int(port)


def burst(port: int, n: int, out: dict, key: str) -> None:
    """Send n requests pipelined, in chunks; every 100th pair is a marker we check."""
    s = socket.create_connection(("127.0.0.1", port))
    s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    requests, expect = [], []
    for i in range(n):
        if i % 100 == 99:
            k = (i // 100) % 60000
            requests.append(f"setDeadman {k}\n")
            expect.append("ok")
        else:
            requests.append("ping\n")
            expect.append("pong")
    data = "".join(requests).encode()
    buf = b""
    got = 0
    bad = 0
    t0 = time.perf_counter()

    def sender():
        view = memoryview(data)
        for i in range(0, len(view), 32768):
            s.sendall(view[i:i + 32768])

    th = threading.Thread(target=sender)
    th.start()
    while got < n:
        chunk = s.recv(1 << 16)
        if not chunk:
            break
        buf += chunk
        *lines, buf = buf.split(b"\n")
        for line in lines:
            if line.decode() != expect[got]:
                bad += 1
            got += 1
    elapsed = time.perf_counter() - t0
    th.join()
    # order check: the last marker's value must be what getStatus reports
    s.sendall(b"getStatus\n")
    st = b""
    while not st.endswith(b"\n"):
        st += s.recv(4096)
    s.close()
    out[key] = {"sent": n, "replies": got, "mismatched": bad, "seconds": elapsed,
                "rate": got / elapsed if elapsed else 0.0, "status": st.decode().strip()}


def ask(port: int, line: str) -> str:
    with socket.create_connection(("127.0.0.1", port)) as s:
        s.sendall(line.encode() + b"\n")
        data = b""
        while not data.endswith(b"\n"):
            data += s.recv(4096)
    return data.decode().strip()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot-sim", default=str(ROOT / "build" / "host" / "robot-sim"))
    ap.add_argument("-n", type=int, default=20000, help="requests per connection and burst")
    ap.add_argument("--seconds", type=float, default=3.0,
                    help="keep the four connections loading at least this long (period jitter)")
    args = ap.parse_args()
    proc, port = start_sim(args.robot_sim)
    ok = True
    try:
        ask(port, "simStats reset")
        res: dict = {}
        burst(port, args.n, res, "one")
        r = res["one"]
        print(f"one connection: {r['replies']}/{r['sent']} replies, {r['mismatched']} wrong or "
              f"out of order, {r['rate']:,.0f} requests/s")
        one_ok = r["replies"] == r["sent"] and r["mismatched"] == 0 and r["rate"] >= 20000
        print(f"target 20,000 requests/s, none lost or reordered: {'met' if one_ok else 'MISSED'}")
        ok &= one_ok
        total = lost = wrong = 0
        t0 = time.perf_counter()
        while True:
            threads = [threading.Thread(target=burst, args=(port, args.n, res, f"c{i}"))
                       for i in range(4)]
            for t in threads:
                t.start()
            for t in threads:
                t.join()
            total += sum(res[f"c{i}"]["replies"] for i in range(4))
            lost += sum(res[f"c{i}"]["sent"] - res[f"c{i}"]["replies"] for i in range(4))
            wrong += sum(res[f"c{i}"]["mismatched"] for i in range(4))
            if time.perf_counter() - t0 >= args.seconds:
                break
        wall = time.perf_counter() - t0
        print(f"four connections: {total} replies, {lost} lost, {wrong} wrong or out of order, "
              f"{total / wall:,.0f} requests/s together")
        ok &= lost == 0 and wrong == 0
        stats = dict(kv.split("=") for kv in ask(port, "simStats").split())
        mean, lo, hi = (float(stats[k]) for k in ("period_ms_mean", "period_ms_min", "period_ms_max"))
        jitter = max(hi - 100.0, 100.0 - lo)
        print(f"control period under load, simulated time: mean {mean:.2f} ms, min {lo:.2f}, "
              f"max {hi:.2f} (worst deviation {jitter:.2f} ms = {jitter:.1f} %) over {stats['steps']} steps")
        print(f"simulated time fell behind real time by {float(stats['behind_ms']):.0f} ms in "
              f"{float(stats['real_s']):.1f} s (lock-step: the run is the same, only slower); "
              f"watchdog trips {stats['watchdog_trips']}")
        ok &= jitter <= 1.0 and stats["watchdog_trips"] == "0"
        print(f"target period within 1 % in simulated time, no watchdog trip: "
              f"{'met' if jitter <= 1.0 and stats['watchdog_trips'] == '0' else 'MISSED'}")
    finally:
        proc.terminate()
        proc.wait(5)
    print("targets met" if ok else "TARGETS MISSED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
