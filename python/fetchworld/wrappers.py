"""The default wrappers of make(): a flat object-vision observation and a
discrete action set over the objects and avatars seen.

Objects and avatars are given slots in the order they are first seen (their
ids are opaque and stable); a slot keeps its thing for the environment's
lifetime, so that the same index means the same ball in every episode.
"""

import math

import numpy as np

from ._wire import wire
from .client import wait
from .spaces import Box, Discrete

try:
    from gymnasium import Wrapper as _Base
except ImportError:
    _Base = object

SHAPES = ("sphere", "box", "cylinder")
OBJECT_FEATURES = 12  # seen, dx, dy, distance, held by me, shape one-hot (3), r, g, b, size
AVATAR_FEATURES = 4  # seen, dx, dy, distance
SELF_FEATURES = 5  # sin yaw, cos yaw, holding, sitting, energy
# Actions without an argument, in this order where the world has them.
PLAIN_ACTIONS = ("drop", "bark", "sit", "jump", "stop")


class _Wrapper(_Base):
    def __init__(self, env):
        if _Base is not object:
            super().__init__(env)
        self.env = env

    def __getattr__(self, name):
        # (Only called for what this wrapper lacks: the inner environment's.)
        if name == "env":  # not set yet: no inner environment to ask
            raise AttributeError(name)
        return getattr(self.env, name)

    @property
    def unwrapped(self):
        return self.env.unwrapped

    def render(self):
        return self.env.render()

    def close(self):
        self.env.close()


class ObjectObservation(_Wrapper):
    """Observations as one float32 vector: the agent's own state, then
    `max_objects` object slots and `max_avatars` avatar slots (positions in
    the agent's frame: x ahead, y to the left), then the last word heard in
    the episode, one-hot over `words` plus one for any other. The percept is
    still in info["percept"]."""

    def __init__(self, env, max_objects=8, max_avatars=2, words=()):
        super().__init__(env)
        self.max_objects, self.max_avatars, self.words = max_objects, max_avatars, list(words)
        self.object_slots, self.avatar_slots = {}, {}  # id -> slot
        self._heard = None
        self._latest_objects = {}  # slot -> SeenObject, of the latest percept
        size = (SELF_FEATURES + max_objects * OBJECT_FEATURES + max_avatars * AVATAR_FEATURES +
                len(self.words) + 1)
        self.observation_space = Box(-np.inf, np.inf, shape=(size,), dtype=np.float32)

    def reset(self, seed=None, options=None):
        percept, info = self.env.reset(seed=seed, options=options)
        self._heard = None
        return self._observe(percept), info

    def step(self, action):
        percept, reward, terminated, truncated, info = self.env.step(action)
        if percept.episode_reset:
            self._heard = None
        return self._observe(percept), reward, terminated, truncated, info

    def slot_object(self, slot):
        """The SeenObject in `slot` in the latest percept, or None."""
        return self._latest_objects.get(slot)

    def slot_id(self, table, slot):
        for thing, s in table.items():
            if s == slot:
                return thing
        return None

    def _slot(self, table, thing, limit):
        if thing not in table and len(table) < limit:
            table[thing] = len(table)
        return table.get(thing)

    def _observe(self, percept):
        me = percept.self
        yaw = me.yaw
        cos, sin = math.cos(yaw), math.sin(yaw)

        def relative(position):
            dx, dy = position.x - me.position.x, position.y - me.position.y
            return cos * dx + sin * dy, -sin * dx + cos * dy, math.hypot(dx, dy)

        obs = np.zeros(self.observation_space.shape, dtype=np.float32)
        obs[:SELF_FEATURES] = (math.sin(yaw), math.cos(yaw), me.holding, me.sitting, me.energy)
        self._latest_objects = {}
        for o in percept.objects:
            slot = self._slot(self.object_slots, o.id, self.max_objects)
            if slot is None:
                continue
            self._latest_objects[slot] = o
            x, y, d = relative(o.position)
            base = SELF_FEATURES + slot * OBJECT_FEATURES
            shape = [1.0 if o.shape == s else 0.0 for s in SHAPES]
            obs[base:base + OBJECT_FEATURES] = (
                1.0, x, y, d, 1.0 if me.holding_id == o.id else 0.0, *shape,
                o.colour.r, o.colour.g, o.colour.b, max(o.size.x, o.size.y, o.size.z))
        avatars = SELF_FEATURES + self.max_objects * OBJECT_FEATURES
        for a in percept.avatars:
            slot = self._slot(self.avatar_slots, a.id, self.max_avatars)
            if slot is None:
                continue
            x, y, d = relative(a.position)
            base = avatars + slot * AVATAR_FEATURES
            obs[base:base + AVATAR_FEATURES] = (1.0, x, y, d)
        for u in percept.heard:
            self._heard = u.text
        if self._heard is not None:
            words = avatars + self.max_avatars * AVATAR_FEATURES
            index = self.words.index(self._heard) if self._heard in self.words else len(self.words)
            obs[words + index] = 1.0
        return obs


class ObjectActions(_Wrapper):
    """Discrete actions: wait; goto each object slot; goto each avatar slot;
    lift each object slot; then the world's actions without an argument
    (drop, bark, sit, jump, stop, where it has them); and turning left and
    right by `turn` radians where it has turn. An action on an empty slot
    waits (info["empty_slot"]). Needs ObjectObservation inside it."""

    def __init__(self, env, turn=0.8):
        super().__init__(env)
        slots = env
        while not isinstance(slots, ObjectObservation):
            if not hasattr(slots, "env"):
                raise TypeError("ObjectActions needs an ObjectObservation inside it")
            slots = slots.env
        self.slots = slots
        available = set(env.actions)
        self.names = ["wait"]
        self.names += [f"goto object {i}" for i in range(slots.max_objects)] if "goto" in available else []
        self.names += [f"goto avatar {i}" for i in range(slots.max_avatars)] if "goto" in available else []
        self.names += [f"lift object {i}" for i in range(slots.max_objects)] if "lift" in available else []
        self.names += [a for a in PLAIN_ACTIONS if a in available]
        self.names += ["turn left", "turn right"] if "turn" in available else []
        self.turn = turn
        self.action_space = Discrete(len(self.names))

    def step(self, action):
        if not self.action_space.contains(action):
            raise ValueError(f"action {action!r} is not in {self.action_space}")
        command, empty = self._command(self.names[int(action)])
        obs, reward, terminated, truncated, info = self.env.step(command)
        info["action"] = self.names[int(action)]
        if empty:
            info["empty_slot"] = True
        return obs, reward, terminated, truncated, info

    def _command(self, name):
        words = name.split()
        command = wire.Command()
        if words[0] in ("goto", "lift"):
            slot = int(words[2])
            if words[1] == "object":
                target = self.slots.slot_object(slot)
                if target is None:
                    return wait(), True
                if words[0] == "goto":
                    command.goto_.object = target.id
                else:
                    command.lift.point.CopyFrom(target.position)
            else:
                avatar = self.slots.slot_id(self.slots.avatar_slots, slot)
                if avatar is None:
                    return wait(), True
                command.goto_.object = avatar
            return command, False
        if words[0] == "turn":
            command.turn.angle = self.turn if words[1] == "left" else -self.turn
            return command, False
        if name == "wait":
            return wait(), False
        getattr(command, name).SetInParent()
        return command, False
