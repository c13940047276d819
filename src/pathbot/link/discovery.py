"""Finding robots on the network over mDNS (``_pathbot._tcp``), with the zeroconf package;
and advertising a robot-sim the way the robot advertises itself."""

from __future__ import annotations

import socket
import time
from dataclasses import dataclass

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
        where = format_address(self.address, self.port)
        return f"{self.name:24} {where:24} fw {self.version} proto {self.protocol}"


def _text(props: dict, key: str) -> str:
    v = props.get(key.encode())
    return v.decode("utf-8", "replace") if isinstance(v, bytes) else "?"


def browse(timeout: float = 3.0, interfaces=None) -> list[FoundRobot]:
    """Every ``_pathbot._tcp`` service that answers within ``timeout`` seconds."""
    from zeroconf import InterfaceChoice, ServiceBrowser, ServiceStateChange, Zeroconf
    zc = Zeroconf(interfaces=interfaces or InterfaceChoice.All)
    names: set[str] = set()

    def on_change(zeroconf, service_type, name, state_change):
        if state_change in (ServiceStateChange.Added, ServiceStateChange.Updated):
            names.add(name)
    try:
        ServiceBrowser(zc, SERVICE, handlers=[on_change])
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            time.sleep(0.05)
        found = []
        for name in sorted(names):
            info = zc.get_service_info(SERVICE, name, timeout=1000)
            if info is None:
                continue
            addresses = info.parsed_addresses()
            if not addresses:
                continue
            short = name.removesuffix("." + SERVICE)
            found.append(FoundRobot(_text(info.properties, "name") if b"name" in info.properties
                                    else short, addresses[0], info.port,
                                    _text(info.properties, "fw"), _text(info.properties, "proto")))
        return found
    finally:
        zc.close()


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
