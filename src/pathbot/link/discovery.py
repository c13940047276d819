"""Finding robots on the network over mDNS (``_pathbot._tcp``), with the zeroconf package;
and advertising a robot-sim the way the robot advertises itself."""

from __future__ import annotations

import socket
import time
from dataclasses import dataclass

from .protocol import safe_text

SERVICE = "_pathbot._tcp.local."


@dataclass(frozen=True)
class FoundRobot:
    """One robot that answered: its instance name, address, port and versions."""

    name: str
    address: str
    port: int
    version: str
    protocol: str

    def line(self) -> str:
        from .protocol import format_address
        where = safe_text(format_address(self.address, self.port))
        name, fw, proto = (safe_text(v) for v in (self.name, self.version, self.protocol))
        return f"{name:24} {where:24} fw {fw} proto {proto}"


def _text(props: dict, key: str) -> str:
    """A TXT value as printable text: control characters escaped (a record could otherwise
    send terminal escapes, or a newline that forges a line of the listing)."""
    v = props.get(key.encode())
    return safe_text(v.decode("utf-8", "replace"))[:64] if isinstance(v, bytes) else "?"


def browse(timeout: float = 3.0, interfaces=None) -> list[FoundRobot]:
    """Every ``_pathbot._tcp`` service that answers within ``timeout`` seconds; returns
    within ``timeout`` plus a second, however many records arrive."""
    from zeroconf import InterfaceChoice, ServiceBrowser, ServiceInfo, ServiceStateChange, Zeroconf
    zc = Zeroconf(interfaces=interfaces or InterfaceChoice.All)
    names: set[str] = set()
    deadline = time.monotonic() + timeout + RESOLVE_S

    def on_change(zeroconf, service_type, name, state_change):
        if state_change in (ServiceStateChange.Added, ServiceStateChange.Updated) \
                and len(names) < MAX_RECORDS:
            names.add(name)

    def resolve(name: str, budget: float):
        info = ServiceInfo(SERVICE, name)
        if info.load_from_cache(zc) or info.request(zc, timeout=budget * 1000):
            return info
        return None
    try:
        ServiceBrowser(zc, SERVICE, handlers=[on_change])
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            time.sleep(0.05)
        return [robot for robot in resolve_all(sorted(names), resolve, deadline) if robot]
    finally:
        zc.close()


RESOLVE_S = 0.9      # after the listening time, this long to resolve what was heard
MAX_RECORDS = 1000   # a flood of records is cut here


def resolve_all(names: list[str], resolve, deadline: float) -> list[FoundRobot | None]:
    """Each name resolved (``resolve(name, seconds)`` gives a ServiceInfo or None), each within
    what is left before ``deadline``; the names left when it passes are skipped."""
    out = []
    for name in names:
        left = deadline - time.monotonic()
        if left <= 0:
            break
        info = resolve(name, min(left, 0.25))
        out.append(_robot(name, info) if info is not None else None)
    return out


def _robot(name: str, info) -> FoundRobot | None:
    addresses = info.parsed_addresses()
    if not addresses:
        return None
    short = safe_text(name.removesuffix("." + SERVICE))[:64]
    props = info.properties or {}
    return FoundRobot(_text(props, "name") if b"name" in props else short, addresses[0],
                      info.port, _text(props, "fw"), _text(props, "proto"))


class Advertiser:
    """Publishes one ``_pathbot._tcp`` service (robot-sim's, for ``make run``) until closed."""

    def __init__(self, name: str, address: str, port: int, version: str, protocol: str,
                 interfaces=None) -> None:
        from zeroconf import InterfaceChoice, ServiceInfo, Zeroconf
        self.zc = Zeroconf(interfaces=interfaces or InterfaceChoice.All)
        host = f"{name.replace(' ', '-')}.local."
        self.info = ServiceInfo(SERVICE, f"{name}.{SERVICE}", port=port, server=host,
                                addresses=[socket.inet_pton(_family(address), address)],
                                properties={"name": name, "fw": version, "proto": protocol})
        self.zc.register_service(self.info, allow_name_change=True)

    def close(self) -> None:
        try:
            self.zc.unregister_service(self.info)
        finally:
            self.zc.close()


def _family(address: str) -> int:
    return socket.AF_INET6 if ":" in address else socket.AF_INET
