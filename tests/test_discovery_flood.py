"""Discovery with a deadline: a flood of bogus mDNS records cannot stretch `pathbot robots`
past its timeout plus a second, and what a record says is printed escaped."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import textwrap
import time

import pytest
from conftest import ROOT

from pathbot.link.discovery import FoundRobot, resolve_all


def test_resolving_stops_at_the_deadline():
    class Info:
        port = 3333
        properties = {b"name": b"r", b"fw": b"1", b"proto": b"3"}

        def parsed_addresses(self):
            return ["10.0.0.1"]

    def slow(name, budget):  # a record that never resolves in time
        time.sleep(budget)
        return None if name.startswith("bogus") else Info()
    t0 = time.monotonic()
    out = resolve_all([f"bogus{i}" for i in range(60)], slow, time.monotonic() + 1.0)
    assert time.monotonic() - t0 < 1.5 and len(out) < 60 and not any(out)
    assert resolve_all(["good"], slow, time.monotonic() + 1.0)[0].address == "10.0.0.1"


def test_a_records_text_is_printed_escaped():
    line = FoundRobot("evil\x1b[2J\nrobot-sim on x", "10.0.0.1", 3333, "1\r", "3").line()
    assert "\x1b" not in line and "\n" not in line and "\r" not in line


FLOOD = textwrap.dedent("""
    import asyncio, socket, sys
    from zeroconf import ServiceInfo
    from zeroconf.asyncio import AsyncZeroconf
    async def main():
        azc = AsyncZeroconf(interfaces=["127.0.0.1"])
        infos = [ServiceInfo("_pathbot._tcp.local.", f"bogus{i}._pathbot._tcp.local.", port=1000 + i,
                             server=f"bogus{i}.local.", addresses=[socket.inet_aton("127.0.0.1")],
                             properties={"name": f"bogus{i}\\x1b[31m\\nFORGED", "fw": "1", "proto": "3"})
                 for i in range(60)]
        tasks = await asyncio.gather(*(azc.async_register_service(i, cooperating_responders=True)
                                       for i in infos))
        await asyncio.gather(*tasks)
        print("READY", flush=True)
        await asyncio.sleep(120)
    asyncio.run(main())
""")

NETNS = textwrap.dedent("""
    set -e
    ip link set lo up
    ip link set lo multicast on
    ip route add 224.0.0.0/4 dev lo
    "$PY" -c "$FLOOD" > flood.out 2>&1 &
    PUB=$!
    for i in $(seq 100); do grep -q READY flood.out && break; sleep 0.1; done
    start=$(date +%s.%N)
    "$PY" -m pathbot.cli robots --timeout 3 > robots.out
    end=$(date +%s.%N)
    echo "elapsed $(echo "$end - $start" | bc)"
    kill $PUB || true
    cat robots.out
""")


def test_a_flood_of_records_cannot_stretch_the_timeout(tmp_path):
    if os.geteuid() != 0 or shutil.which("unshare") is None or shutil.which("ip") is None \
            or shutil.which("bc") is None:
        pytest.skip("needs root, unshare, ip and bc to make a network namespace with multicast")
    if subprocess.run(["unshare", "-n", "true"], capture_output=True).returncode != 0:
        pytest.skip("cannot create a network namespace here")
    env = dict(os.environ, PY=sys.executable, FLOOD=FLOOD,
               PYTHONPATH=str(ROOT / "src"))
    p = subprocess.run(["unshare", "-n", "sh", "-c", NETNS], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stdout + p.stderr
    elapsed = float(p.stdout.split("elapsed ", 1)[1].split()[0])
    assert elapsed < 3 + 1 + 1.5, p.stdout  # the timeout, a second, and the start of Python
    listed = [ln for ln in p.stdout.splitlines() if ln.startswith("bogus")]
    assert listed, p.stdout + (tmp_path / "flood.out").read_text()
    assert not any(ln.startswith("FORGED") for ln in p.stdout.splitlines())  # no forged line
    assert all("\\x1b" in ln and "\x1b" not in ln for ln in listed)
