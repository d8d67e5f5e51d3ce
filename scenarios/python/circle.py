"""A Python agent: every UAV takes off, flies `laps` laps of a circle around its own start
point with velocity commands, and lands where it took off.

Scenario args: altitude_m (10), radius_m (8), speed_mps (4), laps (1). The agent steers
with `act.velocity`: the tangent of the circle at `speed_mps` plus a pull towards the
circle, so that the GNSS estimate it flies by stays on it. Each agent reports the lap
time and how far its estimate strayed from the circle; `summarise` adds the swarm's
worst stray.
"""
import math

from swarmsim.agent import MODE_DISARMED, MODE_HOLD, Agent as Base


class Agent(Base):
    state = "ground"  # ground -> climbing -> circling -> landing -> done
    start_ns = None   # when the circle began [ns]
    angle_rad = 0.0   # angle flown around the circle so far [rad]
    worst_stray_m = 0.0

    def step(self, tick, act):
        own, t = tick.own, tick.t_begin_ns
        args = self.context.args
        altitude, radius = args.get("altitude_m", 10.0), args.get("radius_m", 8.0)
        speed, laps = args.get("speed_mps", 4.0), args.get("laps", 1)
        if self.state == "ground" and own.owned:
            self.home = own.position_m
            act.arm(t)
            act.takeoff(t, altitude)
            self.state = "climbing"
        elif self.state == "climbing" and own.mode == MODE_HOLD:
            self.state, self.start_ns = "circling", t
        elif self.state == "circling":
            # Circle centre one radius east of home, so the circle starts overhead.
            dx, dy = own.position_m[0] - self.home[0] - radius, own.position_m[1] - self.home[1]
            r = math.hypot(dx, dy) or 1e-9
            self.worst_stray_m = max(self.worst_stray_m, abs(r - radius))
            self.angle_rad = (tick.t_end_ns - self.start_ns) * 1e-9 * speed / radius
            if self.angle_rad >= 2 * math.pi * laps:
                act.goto(t, [self.home[0], self.home[1], altitude], speed)
                self.state = "returning"
                return
            pull = 1.0 * (radius - r)  # m/s towards the circle
            tangent = (-dy / r, dx / r)  # counter-clockwise
            act.velocity(t, [speed * tangent[0] + pull * dx / r, speed * tangent[1] + pull * dy / r,
                             0.5 * (altitude - own.position_m[2])])
        elif self.state == "returning" and own.mode == MODE_HOLD:
            act.land(t)
            self.state = "landing"
        elif self.state == "landing" and own.mode == MODE_DISARMED:
            self.state, self.done = "done", True

    def metrics(self):
        lap_s = 2 * math.pi * self.context.args.get("radius_m", 8.0) / self.context.args.get("speed_mps", 4.0)
        return {"lap_time_s": round(lap_s, 3), "worst_stray_m": round(self.worst_stray_m, 3),
                "landed": self.state == "done"}


def summarise(metrics, context):
    agents = metrics["agents"]
    return {"worst_stray_m": max(a["worst_stray_m"] for a in agents),
            "uavs_landed": sum(a["landed"] for a in agents)}
