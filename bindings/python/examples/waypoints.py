"""A MUSCOP-like waypoint mission in Python: take off, fly a square in formation, land.

UAV 0 is the master. Every UAV flies to its slot (its ground offset from the
layout centre) around each waypoint and broadcasts AT w until it is told to
go on; the master waits until it has heard AT w from everyone, then
broadcasts GO w+1 (after the last waypoint: LAND) until everyone has moved
on. Everything between UAVs crosses the simulated radio.
Scenario args: altitude_m, side_m, speed_mps, period_ms.
"""
import struct

from swarmsim.agent import MODE_DISARMED, MODE_HOLD, Agent as Base

AT, GO, LAND = 1, 2, 3


class Agent(Base):
    def __init__(self, uav, ctx):
        a, u = ctx.args, ctx.scenario["uavs"]
        self.id, self.n, self.alt = uav, ctx.uav_count, float(a.get("altitude_m", 10))
        side, self.speed = float(a.get("side_m", 20)), float(a.get("speed_mps", 8))
        self.period = int(float(a.get("period_ms", 200)) * 1e6)
        cx, cy, _ = u["center_m"]
        self.square = [(cx + x, cy + y) for x, y in [(side, 0), (side, side), (0, side), (0, 0)]]
        self.state, self.wp, self.next_tx, self.heard, self.reached = "ground", -1, 0, set(), []

    def slot(self, w):  # this UAV's place in the formation around waypoint w
        return [self.square[w][0] + self.offset[0], self.square[w][1] + self.offset[1], self.alt]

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
                self.fly(w, t, act)
        if self.state == "ground" and own.owned:
            self.offset = (own.position_m[0] - self.square[3][0], own.position_m[1] - self.square[3][1])
            act.arm(t)
            act.takeoff(t, self.alt)
            self.state = "climbing"
        elif self.state in ("climbing", "flying") and own.mode == MODE_HOLD and self.close(own):
            self.state = "at"
            self.heard.add(self.id)
            if self.wp >= 0:
                self.reached.append(self.wp)
                act.event(t, "waypoint_reached", waypoint=self.wp)
        elif self.state == "landing" and own.mode == MODE_DISARMED:
            self.state, self.done = "done", True
        if self.state == "landing" and self.id == 0 and t >= self.next_tx:  # until all heard it
            self.next_tx = t + self.period
            act.send(t, struct.pack("<BBh", LAND, 0, self.wp))
        if self.state == "at" and t >= self.next_tx:
            self.next_tx = t + self.period
            everyone = len(self.heard) == self.n
            if self.id == 0 and everyone:  # the master moves the formation on
                last = self.wp == len(self.square) - 1
                act.send(t, struct.pack("<BBh", LAND if last else GO, 0, self.wp + 1))
                if last:
                    self.state = "landing"
                    act.land(t)
                else:
                    self.fly(self.wp + 1, t, act)
            else:
                act.send(t, struct.pack("<BBh", AT, self.id, self.wp))

    def fly(self, w, t, act):
        self.wp, self.state, self.heard = w, "flying", set()
        act.goto(t, self.slot(w), self.speed)

    def close(self, own):
        target = self.slot(self.wp) if self.wp >= 0 else [*own.position_m[:2], self.alt]
        return sum((p - q) ** 2 for p, q in zip(own.position_m, target)) < 1.0

    def metrics(self):
        return {"waypoints_reached": self.reached}
