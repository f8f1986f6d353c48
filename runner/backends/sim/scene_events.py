"""What the scene tells the executor, read off MuJoCo's contacts every scene tick.

- "contact": a pair of bodies starts touching (apart for CONTACT_LAPSE before), when one is an
  arm link (a knock, a push), the held product (it grazes a board, meets a neighbour), or both
  are products (a shoved neighbour); data: the two bodies' names and the normal force [N].
- "place": a product let go of (placed or dropped) came to rest (runner.backends.sim.settling);
  data: where (scene.Placement) and when the fingers let it go ("released" [s]).
- "push": a product the arm touched came to rest after the arm left it for PUSH_LET_GO; cause
  "tipped" (it does not stand upright any more), "blocked" (it met another body) or "pushed".
"""

from __future__ import annotations

from runner.api.observations import BackendEvent
from runner.backends.sim.mujoco_model import FLOOR
from runner.backends.sim.mujoco_scene import MujocoScene, Touch
from runner.backends.sim.push_episode import PushEpisode
from runner.backends.sim.settling import UPRIGHT, Settling, rest_state, tilt_of

CONTACT_LAPSE = 0.1  # a pair apart this long [s] touching again is a new contact
PUSH_LET_GO = 0.1  # the arm not touching a pushed product this long [s] has let go of it
TOUCH_FORCE = 1e-3  # a contact carrying less [N] is no touch (a graze within MuJoCo's tolerance)


def strongest(touches: list[Touch]) -> dict[tuple[str, str], float]:
    """The largest normal force [N] of each pair (first, second) touching with TOUCH_FORCE or more."""
    pairs: dict[tuple[str, str], float] = {}
    for t in (t for t in touches if t.normal_force >= TOUCH_FORCE):
        pairs[(t.first, t.second)] = max(pairs.get((t.first, t.second), 0.0), t.normal_force)
    return pairs


class SceneWatch:
    """Contact pairs seen, push episodes going on and products settling, between scene ticks."""

    def __init__(self, arm_links: frozenset[str], products: frozenset[str], now: float) -> None:
        self.arm, self.products = arm_links, products
        self._seen: dict[tuple[str, str], float] = {}  # pair -> last time it touched [s]
        self._pushes: dict[str, PushEpisode] = {}
        self._settling: dict[str, tuple[Settling, PushEpisode | None]] = {}
        self._start = now  # contacts of the first tick are the staged scene's, not news
        self._previous: dict[tuple[str, str], float] = {}  # the last tick's pairs
        self._asleep: dict[str, dict[tuple[str, str], float]] = {}  # its pairs when it fell asleep
        # The last update was calm (no contact solved, nothing held, pushed or settling, no arm
        # pair): then its time [s], and the ticks since that changed nothing but their time.
        self._calm: float | None = None
        self._quiet: float | None = None  # the latest of those ticks [s]: _seen owes it

    def released(self, name: str, now: float, tilt: float) -> None:
        """Product `name` was let go of at `now` [s], tilted by `tilt` [rad]: watch it settle."""
        self._pushes.pop(name, None)
        self._settling[name] = (Settling(name, now, tilt), None)

    def update(self, now: float, touches: list[Touch], scene, mj: MujocoScene, held: str | None):
        """The events of this tick (list[BackendEvent]); scene: runner.backends.sim.scene.Scene."""
        if not touches and held is None and self._still(now, mj):
            self._quiet = now  # the sleepers' pairs were seen now, as update would have noted
            return []
        self._settle_quiet()
        touching = strongest(touches)
        calm = not touching and held is None
        pairs = self._with_sleepers(touching, mj.asleep())
        if held is not None:  # the pads carry it now: no push of it goes on, nor any settling
            self._pushes.pop(held, None)
            self._settling.pop(held, None)
        events = self._contacts(now, pairs, held)
        self._arm_touches(now, pairs, scene, held)
        events += self._rests(now, pairs, scene, mj)
        calm = calm and not (self._pushes or self._settling or self._arm_pair(pairs))
        self._calm = now if calm else None
        return events

    def _still(self, now: float, mj: MujocoScene) -> bool:
        """Nothing can happen this tick but the sleepers' pairs being seen again: the last update
        was calm, the same products sleep, and no pair lapsed since (no contact would be new)."""
        if self._calm is None or self._pushes or self._settling:
            return False
        last = self._calm if self._quiet is None else self._quiet
        if now - last > CONTACT_LAPSE or now <= self._start:
            return False
        return mj.asleep() == self._asleep.keys()

    def _settle_quiet(self) -> None:
        """Note the quiet ticks' time on the pairs they saw (the last calm update's)."""
        if self._quiet is not None:
            for pair in self._previous:
                self._seen[pair] = self._quiet
            self._quiet = None

    def _arm_pair(self, pairs: dict) -> bool:
        return any(a in self.arm or b in self.arm for a, b in pairs)

    def _with_sleepers(self, pairs: dict, asleep: frozenset[str]) -> dict:
        """`pairs` and those of every sleeping product as they were before it fell asleep: MuJoCo
        solves no contact of a sleeping product with a board or another sleeper, yet they touch."""
        for name in [n for n in self._asleep if n not in asleep]:
            del self._asleep[name]  # woken: its contacts are solved again
        for name in asleep:
            if name not in self._asleep:
                self._asleep[name] = {p: f for p, f in self._previous.items() if name in p}
        for frozen in self._asleep.values():
            for pair, force in frozen.items():
                pairs.setdefault(pair, force)
        self._previous = pairs
        return pairs

    def _contacts(self, now: float, pairs: dict, held: str | None) -> list[BackendEvent]:
        events = []
        for (a, b), force in pairs.items():
            new = now - self._seen.get((a, b), -1.0) > CONTACT_LAPSE and now > self._start
            self._seen[(a, b)] = now
            cause = self._cause(a, b, held)
            if new and cause is not None:
                data = {"bodies": [a, b], "force": force}
                events.append(BackendEvent(now, "contact", cause, data))
        return events

    def _cause(self, a: str, b: str, held: str | None) -> str | None:
        """ "arm", "held" or "products" for a pair worth an event, else None (a product on a board)."""
        if a in self.arm or b in self.arm:
            return "arm"
        if held in (a, b):
            return "held"
        return "products" if a in self.products and b in self.products else None

    def _arm_touches(self, now: float, pairs: dict, scene, held: str | None) -> None:
        for (a, b), force in pairs.items():
            link, name = (a, b) if a in self.arm else (b, a)
            if link not in self.arm or name == held or name not in self.products:
                continue
            settling = self._settling.get(name)
            if settling is not None and settling[1] is None:
                continue  # just let go of: its "place" event reports where it rests
            episode = self._episode(name, now, scene)
            episode.add(now, link, force, tilt_of(scene.products[name].T_world_object))
        for a, b in pairs:
            for name, other in ((a, b), (b, a)):
                if name in self._pushes and other not in self.arm:
                    self._pushes[name].met(other)
        for name in [n for n, e in self._pushes.items() if e.last < now - PUSH_LET_GO]:
            episode = self._pushes.pop(name)
            self._settling[name] = (Settling(name, now, episode.tilt), episode)

    def _episode(self, name: str, now: float, scene) -> PushEpisode:
        """The push episode of product `name`: going on, taken back from settling, or new."""
        if name in self._settling:
            self._pushes[name] = self._settling.pop(name)[1]
        if name not in self._pushes:
            product = scene.products[name]
            support, _ = scene.resting_on(product)
            self._pushes[name] = PushEpisode(name, product.T_world_object.copy(), now, support)
        return self._pushes[name]

    def _rests(self, now: float, pairs: dict, scene, mj: MujocoScene) -> list[BackendEvent]:
        events = []
        for name, (settling, episode) in list(self._settling.items()):
            if not settling.update(*mj.velocity(name), now):
                continue
            del self._settling[name]
            event = self._rest_event(now, scene, scene.products[name], pairs, settling, episode)
            if event is not None:
                events.append(event)
        return events

    def _leaning_on(self, name: str, support: str | None, pairs: dict) -> str | None:
        """The first body product `name` touches besides its support, the floor and the arm."""
        ignore = {support, FLOOR} | self.arm
        touching = [b if a == name else a for a, b in pairs if name in (a, b)]
        return next((other for other in touching if other not in ignore), None)

    def _rest_event(self, now, scene, product, pairs, settling, episode) -> BackendEvent | None:
        support, _ = scene.resting_on(product)
        leaning = self._leaning_on(product.name, support, pairs)
        tilt = tilt_of(product.T_world_object)
        state = rest_state(tilt, leaning)
        placement = scene.report(product, state, leaning, settling.release_tilt)._asdict()
        if episode is None:
            cause = "settled" if state == UPRIGHT else state
            return BackendEvent(now, "place", cause, {**placement, "released": settling.since})
        if episode.force <= 0.0:  # touched, never pressed
            return None
        tipped = state != UPRIGHT
        cause = "tipped" if tipped else ("blocked" if episode.blocked_by else "pushed")
        data = {**placement, **episode.summary(product.T_world_object, tipped)}
        return BackendEvent(now, "push", cause, data)
