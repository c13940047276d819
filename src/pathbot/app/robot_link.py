"""The robot panel of the simulator: connect, send the path, drive by hand, show telemetry."""

from __future__ import annotations

import math
import time

from ..link.keys import KeyFileError, key_from_text
from ..link.protocol import format_address
from ..planning import to_metres


class RobotLinkMixin:
    """Robot-link actions and link events of :class:`pathbot.app.app.App`; the network work
    itself runs on ``self.link`` (a LinkWorker thread)."""

    # -- the robot link ---------------------------------------------------------------------
    def toggle_connect(self) -> None:
        if self.link.connected:
            self.link.disconnect()
            return
        host = self.panel.host.get_text().strip().removeprefix("[").removesuffix("]")
        try:
            key = key_from_text(self.panel.key.get_text()) or self.link_key
        except KeyFileError as e:
            self.set_status(f"key: {e}", error=True)
            return
        try:
            port = int(self.panel.port.get_text())
            if not 0 < port < 65536:
                raise ValueError
        except ValueError:
            self.set_status("port must be a whole number 1..65535", error=True)
            return
        self.link_state = f"connecting to {format_address(host, port)}…"
        self.panel.link_state.set_text(self.link_state)
        self.link.connect(host, port, key)

    def robot_call(self, name: str, fn) -> None:
        if not self.link.connected:
            self.set_status("not connected to a robot", error=True)
            return
        self.link.call(name, fn)

    def path_metres(self) -> list[tuple[float, float]]:
        return to_metres(self.waypoints, self.doc.cell_size)

    def send_path(self) -> None:
        if not self.waypoints and self.find_path() is None:
            return
        if not self.waypoints:
            return
        points = self.path_metres()
        self.robot_call("send path", lambda c: c.send_path(points, start=False) or len(points))

    def send_drive(self, cmd: str) -> None:
        self.held.sent(time.monotonic())
        if not self.link.connected:
            if cmd != "noMovment":
                self.set_status("not connected to a robot", error=True)
            return
        self.link.call(cmd, lambda c: c.drive_manual(cmd))

    def on_link_event(self, ev) -> None:
        p = self.panel
        if ev.kind == "connected":
            self.link_lost = False
            speed = getattr(self, "manual_speed", None)
            if speed is not None:
                self.link.call("speed", lambda c: c.set_wheel_speed(speed))
            where = format_address(ev.data["host"], ev.data["port"])
            self.link_state = f"connected {where}"
            p.connect.set_text("Disconnect")
            self.set_status(f"connected to {where}")
        elif ev.kind == "disconnected":
            self.link_state = "not connected"
            self.link_lost = "user" not in ev.data.get("reason", "")
            p.connect.set_text("Connect")
            self.telemetry = {}
            self.held.cmd = None
            self.set_status(f"robot link closed: {ev.data.get('reason', '')}",
                            error="user" not in ev.data.get("reason", ""))
        elif ev.kind == "error":
            self.set_status(f"robot: {ev.data['message']}", error=True)
            if not self.link.connected:
                self.link_state = "not connected"
                p.connect.set_text("Connect")
        elif ev.kind == "done" and ev.data["name"] == "send path":
            self.sent_path = list(self.waypoints)
            self.reported_trail = []
            self.set_status(f"path sent: {ev.data['result']} waypoints; press Start")
        elif ev.kind == "telemetry":
            self.telemetry = ev.data
            x, y = ev.data["x"] / self.doc.cell_size, ev.data["y"] / self.doc.cell_size
            if not self.reported_trail or math.hypot(x - self.reported_trail[-1][0],
                                                     y - self.reported_trail[-1][1]) > 0.05:
                self.reported_trail.append((x, y))
            self.link_state = (f"connected, rtt {ev.data['rtt'] * 1000:.1f} ms, "
                               f"{ev.data['status'].get('mode', '?')} "
                               f"{ev.data['status'].get('state', '?')}")
        p.link_state.set_text(self.link_state)
        t = self.telemetry
        if t:
            p.telemetry[0].set_text(f"wheels L {t['left']:+.2f}  R {t['right']:+.2f} rad/s")
            err = self.cross_track_error()
            p.telemetry[1].set_text(f"pose {t['x']:.2f} {t['y']:.2f} m {t['theta']:+.2f} rad"
                                    + (f", xte {err * self.doc.cell_size * 100:.1f} cm"
                                       if err is not None else ""))
        else:
            p.telemetry[0].set_text("")
            p.telemetry[1].set_text("")

    def emergency_stop(self) -> None:
        """Esc: ``stop`` to the robot at once (every motion, any mode), and the disc halts."""
        self.robot.running = False
        self.held.cmd = None
        if self.link.connected:
            self.link.call("stop", lambda c: c.stop())
            self.set_status("EMERGENCY STOP sent to the robot", error=True)
        else:
            self.set_status("stopped (no robot connected)")

    def set_manual_speed(self, rad_s: float) -> None:
        """The speed slider: the robot's manual drive speed (setWheelRadialSpeed)."""
        v = round(rad_s, 1)
        if self.link.connected:
            self.link.call("speed", lambda c: c.set_wheel_speed(v))
        self.set_status(f"manual speed {v:.1f} rad/s" + ("" if self.link.connected else
                                                            " (sent when connected)"))
        self.manual_speed = v

    def light_drive_buttons(self) -> None:
        """The on-screen W/A/S/D buttons look pressed while their key is held."""
        p = self.panel
        for cmd, button in (("forward", p.fwd), ("backwards", p.back), ("turnLeft", p.left),
                            ("turnRight", p.right)):
            held = self.held.cmd == cmd
            if held != button.is_selected:
                button.select() if held else button.unselect()

    def pose_reported(self) -> bool:
        """The robot's pose is drawn once it means something: after a path was sent, or
        once it reports a pose other than the origin it starts at."""
        t = self.telemetry
        return bool(self.sent_path) or (t.get("x", 0.0), t.get("y", 0.0)) != (0.0, 0.0)

    def on_robot_picked(self, robot) -> None:
        """A robot picked from the Find list: its address goes into the host and port fields."""
        if robot is None:
            return
        self.panel.host.set_text(robot.address)
        self.panel.port.set_text(str(robot.port))
        self.set_status(f"picked {robot.name} at {format_address(robot.address, robot.port)}: "
                        "press Connect")

    def link_colour(self) -> tuple[int, int, int]:
        """Green connected, amber connecting, red lost, grey not connected."""
        state = self.link_state
        if state.startswith("connected"):
            return (80, 200, 90)
        if state.startswith("connecting"):
            return (230, 170, 40)
        return (220, 70, 60) if getattr(self, "link_lost", False) else (120, 120, 120)

    def draw_robot_lights(self) -> None:
        """The link state's colour, the robot's three status LEDs as it shows them, and its
        battery, red when low."""
        import pygame
        clip = self.screen.get_clip()
        self.screen.set_clip(self.panel.c.rect)  # the panel may be scrolled
        self._draw_lights(pygame)
        self.screen.set_clip(clip)

    def _draw_lights(self, pygame) -> None:
        lab = self.panel.link_state.rect
        pygame.draw.circle(self.screen, self.link_colour(), (lab.x + 8, lab.centery), 6)
        rect = self.panel.leds_rect
        t = self.telemetry
        leds = t.get("leds") if t else None
        for i in range(3):
            centre = (rect.x + 10 + 24 * i, rect.centery)
            colour = _visible(leds[0][i]) if leds else (70, 70, 70)
            pygame.draw.circle(self.screen, colour, centre, 8)
            pygame.draw.circle(self.screen, (20, 20, 20), centre, 8, 1)
        text, colour = "LEDs, battery", (150, 150, 150)
        if t:
            level = t["status"].get("battery_level", "unknown")
            battery = t.get("battery")
            text = (f"{leds[1] if leds else '?'}  "
                    + (f"{battery[0]:.2f} V {battery[1]:.0f} %" if battery else "battery ?")
                    + (f" {level}" if level in ("low", "cutoff") else ""))
            colour = (235, 70, 60) if level in ("low", "cutoff") else (200, 220, 200)
        self.screen.blit(self.font.render(text, True, colour), (rect.x + 80, rect.y + 3))

    def cross_track_error(self) -> float | None:
        """Largest distance (cells) of the reported trail from the path the robot was sent."""
        if len(self.sent_path) < 2 or not self.reported_trail:
            return None
        pts = [(x + 0.5, y + 0.5) for x, y in self.sent_path]
        return max(_dist_to_polyline(p, pts) for p in self.reported_trail)


def _visible(rgb: tuple[int, int, int]) -> tuple[int, int, int]:
    """An LED colour as a person sees it: the robot drives them dim; scale up to full."""
    peak = max(rgb)
    return (40, 40, 40) if peak == 0 else tuple(min(255, round(c * 255 / peak)) for c in rgb)


def _dist_to_polyline(p, pts) -> float:
    best = math.inf
    for (ax, ay), (bx, by) in zip(pts, pts[1:]):
        vx, vy = bx - ax, by - ay
        L = vx * vx + vy * vy
        t = 0.0 if L == 0 else max(0.0, min(1.0, ((p[0] - ax) * vx + (p[1] - ay) * vy) / L))
        best = min(best, math.hypot(p[0] - ax - t * vx, p[1] - ay - t * vy))
    return best
