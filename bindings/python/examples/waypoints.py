"""A MUSCOP-like waypoint mission in Python: take off, fly a square in formation, land.

Each UAV flies to its slot (its ground offset) around each corner and
broadcasts AT w until told to go on; the master (UAV 0), once it has heard AT w
from everyone, broadcasts GO w+1 (after the last corner LAND) and keeps
repeating where it is until all follow. Everything between UAVs crosses the
simulated radio. Scenario args: altitude_m, side_m, speed_mps, period_ms.
"""
import struct

from swarmsim.agent import MODE_DISARMED, MODE_HOLD, Agent as Base

AT, GO, LAND = 1, 2, 3


class Agent(Base):
    def __init__(self, uav, ctx):
        a, (cx, cy, _) = ctx.args, ctx.scenario["uavs"]["center_m"]
        self.id, self.n, self.alt = uav, ctx.uav_count, a.get("altitude_m", 10)
        side, self.speed, self.period = a.get("side_m", 20), a.get("speed_mps", 8), int(a.get("period_ms", 200) * 1e6)
        self.square = [(cx + x, cy + y) for x, y in [(side, 0), (side, side), (0, side), (0, 0)]]
        self.state, self.wp, self.next_tx, self.heard, self.reached = "ground", -1, 0, set(), []

    def target(self, own):  # own slot around the current waypoint (or straight above the start)
        if self.wp < 0:
            return [own.position_m[0], own.position_m[1], self.alt]
        return [self.square[self.wp][0] + self.offset[0], self.square[self.wp][1] + self.offset[1], self.alt]

    def fly(self, w, t, own, act):
        self.wp, self.state, self.heard = w, "flying", set()
        act.goto(t, self.target(own), self.speed)

    def step(self, tick, act):
        own, t = tick.own, tick.t_begin_ns
        for rx in tick.received:
            kind, src, w = struct.unpack("<BBh", rx.data)
            if kind == AT and w == self.wp:
                self.heard.add(src)
            elif kind == LAND and self.state == "at":
                self.state = "landing"
                act.land(t)
            elif src == 0 and w > self.wp and self.state == "at":  # GO, or the master already there
                self.fly(w, t, own, act)
        if self.state == "ground" and own.owned:
            self.offset = (own.position_m[0] - self.square[3][0], own.position_m[1] - self.square[3][1])
            act.arm(t)
            act.takeoff(t, self.alt)
            self.state = "flying"
        elif self.state == "flying" and own.mode == MODE_HOLD and \
                sum((p - q) ** 2 for p, q in zip(own.position_m, self.target(own))) < 1.0:
            self.state = "at"
            self.heard.add(self.id)
            if self.wp >= 0:
                self.reached.append(self.wp)
                act.event(t, "waypoint_reached", waypoint=self.wp)
        elif self.state == "landing" and own.mode == MODE_DISARMED:
            self.state, self.done = "done", True
        if self.state in ("at", "landing") and t >= self.next_tx:
            self.next_tx = t + self.period
            if self.state == "landing":  # the master repeats LAND until it is down
                if self.id == 0:
                    act.send(t, struct.pack("<BBh", LAND, 0, self.wp))
            elif self.id == 0 and len(self.heard) == self.n:  # everyone here: move on
                last = self.wp == len(self.square) - 1
                act.send(t, struct.pack("<BBh", LAND if last else GO, 0, self.wp + 1))
                if last:
                    self.state = "landing"
                    act.land(t)
                else:
                    self.fly(self.wp + 1, t, own, act)
            else:
                act.send(t, struct.pack("<BBh", AT, self.id, self.wp))

    def metrics(self):
        return {"waypoints_reached": self.reached}
