"""The robot panel of the simulator: connect, send the path, drive by hand, show telemetry."""

from __future__ import annotations

import math
import time
from collections.abc import Callable

import pygame

from ..link import HeldDrive
from ..link.keys import KeyFileError, key_from_text
from ..link.protocol import format_address
from ..link.stops import REASONS
from ..planning import line_of_sight, nearest_wall_point, to_metres
from ..planning.planner import inflated_grid
from ..session.timeline import distance_to_polyline
from ..sim.world import walls_of
from . import colors as C
from .colors import CONTACT
from .lang import tr, ui, word
from .panel import TURN_SPEED
from .status_line import fit_text

TURNS = ("turnLeft", "turnRight")
LINK_TEXT = {"not connected": "link.not_connected", "connecting": "link.connecting",
             "connected": "link.connected", "lost": "link.lost"}  # the panel's link line
# the robot's state as the status line tells it (the robot reports it in getStatus)
ROBOT_NEWS = {"driving": ("robot_driving", False), "arrived": ("robot_arrived", False),
              "blocked": ("robot_blocked", True), "fault": ("robot_fault", True)}


class RobotPanel:
    """The robot panel, a component of the window: it owns the link's state as shown, the
    robot's telemetry and reported trail, the path it was sent and the W/A/S/D drive. The
    network work itself runs on ``link`` (a LinkWorker thread). Built with the panel, the
    document, the planner, the localizer, the robot tools, the disc and the robot finder
    it works with, the status line, and the link key from the command line."""

    def __init__(self, link, panel, document, plans, localization, tools, robot, finder,
                 say: Callable[..., None], key: bytes | None) -> None:
        self.link, self.panel, self.document, self.plans = link, panel, document, plans
        self.localization, self.tools, self.robot, self.finder = localization, tools, robot, finder
        self.say, self.link_key = say, key  # from --key-file or $PATHBOT_KEY_FILE; the Key field overrides it
        self.link_state = "not connected"  # or connecting, connected, lost
        self._shown: tuple = ()  # what the wheels and pose lines say now
        self.telemetry: dict = {}
        self.reported_trail: list[tuple[float, float]] = []
        self.sent_path: list[tuple[int, int]] = []  # the waypoints the robot was given
        self.held = HeldDrive()
        self.turn_speed = TURN_SPEED[0]  # rad/s of the wheels in an A/D turn
        self.manual_speed: float | None = None  # the Speed slider's value once moved, sent on connect
        self.world_sent: tuple | bool | None = None  # the map robot-sim has; False: not robot-sim
        self.robot_seen: tuple[str, str] | None = None  # the robot's last mode and state
        self._checked: object = None  # the map guard_path last checked the sent path on

    @property
    def doc(self):
        return self.document.doc

    def forget(self) -> None:
        """Another map: the last one's reported trail and sent path go."""
        self.reported_trail = []
        self.sent_path = []

    def resync(self) -> None:
        """robot-sim's walls are sent again with the next frame."""
        self.world_sent = None

    def update(self, sync: bool) -> None:
        """Each frame: robot-sim's walls follow the map (``sync``: no stroke under way), a
        robot search's end is told, a held W/A/S/D key is sent again, the drive buttons light."""
        if sync:
            self.guard_path()
            self.sync_world()
        found = self.finder.update()  # the end of a Find robots search
        if found:
            name, values = found
            self.say(name, error=name in ("none_found", "search_failed"), **values)
        again = self.held.due(time.monotonic())
        if again:
            self.send_drive(again, repeat=True)
        self.light_drive_buttons()

    # -- the robot link ---------------------------------------------------------------------
    def toggle_connect(self) -> None:
        if self.link.connected:
            self.link.disconnect()
            return
        host = self.panel.host.get_text().strip().removeprefix("[").removesuffix("]")
        try:
            key = key_from_text(self.panel.key.get_text()) or self.link_key
        except KeyFileError as e:
            self.say("bad_key", error=True, why=e)
            return
        try:
            port = int(self.panel.port.get_text())
            if not 0 < port < 65536:
                raise ValueError
        except ValueError:
            self.say("bad_port", error=True)
            return
        self.show_link("connecting", where=format_address(host, port))
        self.link.connect(host, port, key)

    def show_link(self, state: str, **values: str) -> None:
        """The link's state (not connected, connecting, connected, lost), its line in the
        panel and the Connect / Disconnect button."""
        self.link_state = state
        self.panel.link_state.set_text(ui(LINK_TEXT[state]), text_kwargs=values)
        self.panel.connect.set_text(ui("panel.disconnect" if state == "connected" else "panel.connect"))

    def find_robots(self) -> None:
        """The Find robots button: an mDNS search off the frame loop (its end is told later)."""
        name, values = self.finder.start()
        self.say(name, **values)

    def robot_call(self, name: str, fn) -> None:
        if not self.link.connected:
            self.say("not_connected", error=True)
            return
        self.link.call(name, fn)

    def path_metres(self) -> list[tuple[float, float]]:
        return to_metres(self.plans.waypoints, self.doc.cell_size)

    def send_path(self) -> None:
        """Send the robot's plan (its body and clearance kept off the walls); robot-sim gets
        the map as shown first."""
        if not self.plans.robot_plan():
            return
        points = self.path_metres()
        self.sync_world()
        place = self.localization.place_at_robot  # in the same job: no scan is matched between

        def send(c) -> list[tuple[float, float]]:
            c.send_path(points, start=False)
            place(c)
            return points
        self.robot_call("send path", send)

    def guard_path(self) -> None:
        """After an edit, a robot driving the path it was sent is stopped, and told why, if
        the new walls (with its body's margin) stand on what is left of that path: it would
        drive into them. Send path then plans again around them."""
        token = self.doc.grid.content_token()
        if token == self._checked:
            return
        self._checked = token
        st = self.telemetry.get("status", {}) if self.telemetry else {}
        if (st.get("mode") != "auto" or st.get("state") != "driving" or len(self.sent_path) < 2
                or not self.link.connected):
            return
        d = self.doc
        body = d.robot.body(d.cell_size)
        work = inflated_grid(d.grid, body, True) if body > 0 else d.grid
        wp = int(st.get("wp", "0")) if st.get("wp", "0").isdigit() else 0
        ahead = self.sent_path[max(0, wp - 1):]
        if all(line_of_sight(work, a, b, True) for a, b in zip(ahead, ahead[1:])):
            return
        self.link.call("stop", lambda c: c.stop())
        self.say("robot_stopped_edit", error=True)

    def sync_world(self) -> None:
        """robot-sim drives in the map the window shows: after an edit, New or Open, and on
        connect, its walls go to robot-sim (a real robot declines and is not asked again)."""
        d = self.doc
        world = (d.grid.content_token(), d.cell_size, d.robot.radius)
        if not self.link.connected or world == self.world_sent or self.world_sent is False:
            return
        self.world_sent = world
        walls, size, radius = walls_of(d.grid), d.cell_size, d.robot.radius
        grid, start = d.grid.copy(), d.start
        place = self.localization.place_at_robot

        def load(c) -> bool | str:
            """The walls; a robot that stands inside one of them goes to the map's start."""
            if not c.load_world(walls, size, radius):
                return False
            x, y, _ = c.true_pose()
            wx, wy = nearest_wall_point(grid, x / size, y / size)
            if start is not None and math.hypot(wx * size - x, wy * size - y) < radius:
                c.set_pose((start[0] + 0.5) * size, (start[1] + 0.5) * size, 0.0)
                place(c)  # the localizer starts where the robot was put
                return "placed"
            return True
        self.link.call("world", load)

    def send_drive(self, cmd: str, repeat: bool = False) -> None:
        """W/S drive at the manual speed; A/D turn at the turn speed (small corrections). A
        held key's ``repeat`` says nothing: the robot's own news (blocked, a fault) stays."""
        self.held.sent(time.monotonic())
        if not self.link.connected:
            if cmd != "noMovment":
                self.say("not_connected", error=True)
            return
        turn = self.turn_speed if cmd in TURNS else None
        self.link.call(cmd, lambda c: c.drive_manual(cmd, turn_speed=turn))
        if cmd != "noMovment" and not repeat:
            self.say("robot_manual")

    def on_link_event(self, ev) -> None:
        if self.tools.on_link_event(ev):
            return
        handler = {"connected": self._on_connected, "disconnected": self._on_disconnected,
                   "error": self._on_link_error, "telemetry": self._on_telemetry}.get(ev.kind)
        if handler is not None:
            handler(ev.data)
        elif ev.kind == "done" and ev.data["name"] == "world" and ev.data["result"] is False:
            self.world_sent = False  # a real robot: it has its own world
        elif ev.kind == "done" and ev.data["name"] == "world" and ev.data["result"] == "placed":
            self.say("robot_placed")
        elif ev.kind == "done" and ev.data["name"] == "send path":
            self.sent_path = list(self.plans.waypoints)
            self.reported_trail = []
            self.say("path_sent", n=len(ev.data["result"]))
        self._show_telemetry()

    def _on_connected(self, data: dict) -> None:
        self.robot_seen = None
        self.world_sent = None
        speed = self.manual_speed
        if speed is not None:
            self.link.call("speed", lambda c: c.set_wheel_speed(speed))
        self.localization.start(self.doc)
        where = format_address(data["host"], data["port"])
        self.show_link("connected", where=where)
        self.say("connected", where=where)

    def _on_disconnected(self, data: dict) -> None:
        reason = data.get("reason", "")
        lost = "user" not in reason
        self.localization.stop()
        self.show_link("lost" if lost else "not connected")
        self.telemetry = {}
        self.held.cmd = None
        if lost:
            self.say("link_lost", error=True, reason=reason)
        else:
            self.say("disconnected")

    def _on_link_error(self, data: dict) -> None:
        self.say("robot_error", error=True, message=data["message"])
        if not self.link.connected:
            self.show_link("not connected")

    def _on_telemetry(self, data: dict) -> None:
        self.telemetry = data
        x, y = data["x"] / self.doc.cell_size, data["y"] / self.doc.cell_size
        if not self.reported_trail or math.hypot(x - self.reported_trail[-1][0],
                                                 y - self.reported_trail[-1][1]) > 0.05:
            self.reported_trail.append((x, y))
        st = data["status"]
        mode, state = st.get("mode", "?"), st.get("state", "?")
        why = self.stop_words(st) if state in ("blocked", "fault", "stopped") else ""
        where = self.localization.status_words()
        label, width = self.panel.link_state, self.panel.link_state.rect.w - 8
        shown = word("robot_state", state) + (f" ({why})" if why else "") + (f", {where}" if where else "")
        rtt = data["rtt"] * 1000  # whole ms: a tenth flickers from poll to poll
        text = tr("link.telemetry", ms="<1" if rtt < 1 else f"{rtt:.0f}", mode=word("robot_mode", mode),
                  state=shown)
        if label.font.size(text)[0] > width:  # too long: the state first (the dot says connected)
            text = fit_text(label.font, f"{word('robot_mode', mode)} {shown}", width)
        if text != label.text:
            label.set_text(text)
        self._robot_news(mode, state, st)

    def stop_words(self, status: dict) -> str:
        """Why the robot stopped (getStatus reason=, late_ms=), in the window's language."""
        reason = status.get("reason", "")
        if reason in ("", "none", "arrived"):
            return ""
        if reason not in REASONS:  # a newer firmware's reason: shown as it came
            return reason
        return tr("stop_reason." + reason, late=status.get("late_ms", "?"))

    def _robot_news(self, mode: str, state: str, status: dict) -> None:
        """Tell a change of the robot's state in the status line: driving, arrived, blocked
        (where it touched the wall), a fault (its cause)."""
        seen, self.robot_seen = self.robot_seen, (mode, state)
        if seen is None or seen == (mode, state):
            return
        if state == "stopped" and status.get("reason") == "battery_cutoff":
            self.say("robot_stopped_why", error=True, why=self.stop_words(status))
            return
        if state not in ROBOT_NEWS:
            return
        name, error = ROBOT_NEWS[state]
        values = {}
        if name == "robot_driving" and mode == "manual":
            name = "robot_manual"
        elif name == "robot_blocked" and self.telemetry.get("true"):
            x, y = self.telemetry["true"][:2]
            name, values = "robot_blocked_at", {"x": f"{x:.2f}", "y": f"{y:.2f}"}
        elif name == "robot_fault":
            name, values = "robot_fault_why", {"why": self.stop_words(status) or "?"}
        self.say(name, error=error, **values)

    def contact(self) -> tuple[tuple[float, float], tuple[float, float]] | None:
        """When the robot is blocked: robot-sim's true position and the wall point nearest to
        it (cells), where the disc touched."""
        t = self.telemetry
        if not t.get("true") or t["status"].get("state") != "blocked":
            return None
        size = self.doc.cell_size
        cx, cy = t["true"][0] / size, t["true"][1] / size
        return (cx, cy), nearest_wall_point(self.doc.grid, cx, cy)

    def _show_telemetry(self) -> None:
        """The wheels and pose lines; set only when what they say changes (a label's text
        is rendered again on every set, and a still robot's lines stay the same)."""
        p, t = self.panel, self.telemetry
        if not t:
            lines: tuple = ()
        else:
            # the distance from the path sent: only while the robot drives that path (auto mode)
            err = self.cross_track_error() if t["status"].get("mode") == "auto" else None
            xte = tr("link.xte", cm=f"{err * self.doc.cell_size * 100:.1f}") if err is not None else ""
            lines = ({"left": f"{t['left']:+.2f}", "right": f"{t['right']:+.2f}"},
                     {"x": f"{t['x']:.2f}", "y": f"{t['y']:.2f}", "theta": f"{t['theta']:+.2f}", "xte": xte})
        if lines == self._shown:
            return
        self._shown = lines
        if not lines:
            p.telemetry[0].set_text("")
            p.telemetry[1].set_text("")
            return
        p.telemetry[0].set_text(ui("link.wheels"), text_kwargs=lines[0])
        p.telemetry[1].set_text(ui("link.pose"), text_kwargs=lines[1])

    def picture_key(self) -> tuple:
        """What the window draws of the telemetry: a new poll that changes none of it (a
        robot standing still) draws nothing again."""
        t = self.telemetry
        if not t:
            return ()
        true, battery, leds = t.get("true"), t.get("battery"), t.get("leds")
        leds = (tuple(leds[0]), leds[1]) if leds else None
        battery = (f"{battery[0]:.2f}", f"{battery[1]:.0f}") if battery else None  # as shown
        return (round(t["x"], 3), round(t["y"], 3), round(t["theta"], 3), leds, battery,
                t["status"].get("state"), t["status"].get("battery_level"),
                tuple(round(v, 3) for v in true) if true else None,
                self.panel.link_state.text, tuple(tuple(line.items()) for line in self._shown))

    def emergency_stop(self) -> None:
        """Esc: ``stop`` to the robot at once (every motion, any mode), and the disc halts."""
        self.robot.running = False
        self.held.cmd = None
        if self.link.connected:
            self.link.call("stop", lambda c: c.stop())
            self.say("estop", error=True)
        else:
            self.say("estop_local")

    def on_slider(self, slider) -> None:
        """The Speed and Turn sliders."""
        if slider is self.panel.speed:
            self.set_manual_speed(self.panel.show_value(slider))
        elif slider is self.panel.turn:
            self.set_turn_speed(self.panel.show_value(slider))

    def true_pose(self):
        """robot-sim's true pose, for the tests' oracle drawing (None on a real robot)."""
        return self.telemetry.get("true") if self.telemetry else None

    def set_manual_speed(self, rad_s: float) -> None:
        """The speed slider: the robot's manual drive speed (setWheelRadialSpeed)."""
        v = round(rad_s, 1)
        if self.link.connected:
            self.link.call("speed", lambda c: c.set_wheel_speed(v))
        self.say("manual_speed" if self.link.connected else "manual_speed_later",
                        v=f"{v:.1f}")
        self.manual_speed = v

    def set_turn_speed(self, rad_s: float) -> None:
        """The turn slider: the wheel speed of A/D turns (sent with each turn as setSpeed)."""
        self.turn_speed = round(rad_s, 1)
        self.say("turn_speed", v=f"{self.turn_speed:.1f}")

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
        once it reports a pose away from the origin it starts at (position fixes on robot-sim
        move it by millimetres)."""
        t = self.telemetry
        return bool(self.sent_path) or math.hypot(t.get("x", 0.0), t.get("y", 0.0)) > 0.05

    def on_robot_picked(self, robot) -> None:
        """A robot picked from the Find list: its address goes into the host and port fields."""
        if robot is None:
            return
        self.panel.host.set_text(robot.address)
        self.panel.port.set_text(str(robot.port))
        self.say("picked", name=robot.name, where=format_address(robot.address, robot.port))

    def link_colour(self) -> tuple[int, int, int]:
        """Green connected, amber connecting, red lost, grey not connected."""
        return {"connected": (80, 200, 90), "connecting": (230, 170, 40),
                "lost": (220, 70, 60)}.get(self.link_state, (120, 120, 120))

    def draw_pose(self, screen: pygame.Surface, view) -> None:
        """The pose the robot reports, and the trail of it."""
        t = self.telemetry
        if not t or not self.pose_reported():
            return
        s, size = view.scale, self.doc.cell_size
        if len(self.reported_trail) > 1:
            pts = [view.to_screen(x, y) for x, y in self.reported_trail]
            pygame.draw.lines(screen, C.REPORTED_TRAIL, False, pts, max(1, int(s / 8)))
        cx, cy = view.to_screen(t["x"] / size, t["y"] / size)
        r = max(4.0, 0.4 * s)
        pygame.draw.circle(screen, C.REPORTED, (cx, cy), r, 2)
        pygame.draw.line(screen, C.REPORTED, (cx, cy),
                         (cx + r * math.cos(t["theta"]), cy + r * math.sin(t["theta"])), 2)

    def draw_contact(self, screen: pygame.Surface, view) -> None:
        """A blocked robot: its true disc (robot-sim's) and a cross where it touched the wall."""
        hit = self.contact()
        if hit is None:
            return
        (cx, cy), (wx, wy) = hit
        s = view.scale
        centre = view.to_screen(cx, cy)
        r = max(3.0, self.doc.robot.radius / self.doc.cell_size * s)
        pygame.draw.circle(screen, CONTACT, centre, r, 2)
        px, py = view.to_screen(wx, wy)
        k = max(4.0, s / 3)
        pygame.draw.line(screen, CONTACT, (px - k, py - k), (px + k, py + k), 3)
        pygame.draw.line(screen, CONTACT, (px - k, py + k), (px + k, py - k), 3)

    def draw_lights(self, screen: pygame.Surface, font) -> None:
        """The link state's colour, the robot's three status LEDs as it shows them, and its
        battery, red when low."""
        clip = screen.get_clip()
        screen.set_clip(self.panel.c.rect)  # the panel may be scrolled
        self._draw_lights(screen, font)
        screen.set_clip(clip)

    def _draw_lights(self, screen: pygame.Surface, font) -> None:
        lab = self.panel.link_state.rect
        pygame.draw.circle(screen, self.link_colour(), (lab.x - 10, lab.centery), 6)
        rect = self.panel.leds_rect
        t = self.telemetry
        leds = t.get("leds") if t else None
        for i in range(3):
            centre = (rect.x + 10 + 24 * i, rect.centery)
            colour = _visible(leds[0][i]) if leds else (70, 70, 70)
            pygame.draw.circle(screen, colour, centre, 8)
            pygame.draw.circle(screen, (20, 20, 20), centre, 8, 1)
        text, colour = tr("link.lights"), (150, 150, 150)
        if t:
            level = t["status"].get("battery_level", "unknown")
            battery = t.get("battery")
            text = (f"{word('led', leds[1]) if leds else '?'}  "
                    + (f"{battery[0]:.2f} V {battery[1]:.0f} %" if battery else tr("link.battery_unknown"))
                    + (f" {word('battery', level)}" if level in ("low", "cutoff") else ""))
            colour = (235, 70, 60) if level in ("low", "cutoff") else (200, 220, 200)
        screen.blit(font.render(text, True, colour), (rect.x + 80, rect.y + 3))

    def cross_track_error(self) -> float | None:
        """Largest distance (cells) of the reported trail from the path the robot was sent."""
        if len(self.sent_path) < 2 or not self.reported_trail:
            return None
        pts = [(x + 0.5, y + 0.5) for x, y in self.sent_path]
        return max(distance_to_polyline(p, pts) for p in self.reported_trail)


def _visible(rgb: tuple[int, int, int]) -> tuple[int, int, int]:
    """An LED colour as a person sees it: the robot drives them dim; scale up to full."""
    peak = max(rgb)
    return (40, 40, 40) if peak == 0 else tuple(min(255, round(c * 255 / peak)) for c in rgb)
