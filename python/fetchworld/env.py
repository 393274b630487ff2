"""FetchWorldEnv: an agent slot of a lockstep simserver with the Gymnasium
API. Episodes are the teacher's (teacher-bot and its curriculum): reset()
waits for the next one to begin, step() ends the agent's turn in one frame.

The raw environment observes wire.Percept messages and takes wire.Command
actions (None waits); wrappers.py gives the flat observation and discrete
actions of make().
"""

import numpy as np

from ._wire import wire
from .client import Client, wait

try:
    from gymnasium import Env as _Base
except ImportError:
    _Base = object


class TeachingEnded(Exception):
    """reset() after the teacher's last episode: no episode follows."""


class FetchWorldEnv(_Base):
    """reset(seed=None, options=None) -> (percept, info);
    step(command) -> (percept, reward, terminated, truncated, info).

    An episode ends when the teacher resets the world (the next episode's
    start, or the end of teaching); the frame of the reset is returned with
    the ending step and again by the following reset(), which raises
    TeachingEnded when no episode follows. It is truncated when
    the teacher says it ran out of time (Percept.episode_timed_out) and
    terminated otherwise (a success, or a rule's failure). With
    `episode_seconds`, an episode going a second past that is truncated by
    the environment itself (its teacher may have gone); and reset() gives up
    with TimeoutError when no episode begins within `reset_timeout`
    simulated seconds. `info` carries the percept, the command's reply, the
    current episode's simulated start time and, at an end, how long the
    ended one lasted (episode_seconds).
    """

    metadata = {"render_modes": []}
    render_mode = None  # the world is watched in the browser viewer (simserver --http)
    spec = None
    reward_range = (-float("inf"), float("inf"))
    observation_space = None  # a wire.Percept: see wrappers.ObjectObservation
    action_space = None  # a wire.Command: see wrappers.ObjectActions

    def __init__(self, port, host="127.0.0.1", name="gym-agent", token="",
                 episode_seconds=None, timeout=30.0, reset_timeout=120.0):
        self.client = Client(host, port, timeout=timeout)
        self.welcome = self.client.hello(wire.ROLE_AGENT, name, wire.VISION_OBJECT, token)
        if not self.welcome.lockstep:
            self.client.close()
            raise ValueError("FetchWorldEnv needs a lockstep server (simserver --lockstep): "
                             "a step is one frame")
        self.episode_seconds = episode_seconds
        self.reset_timeout = reset_timeout
        self.actions = list(self.welcome.world.actions)
        self.np_random = np.random.default_rng()
        self._percept = self.client.next_percept()  # the first frame awaits our turn
        self._fresh = self._percept.episode_reset  # begins an episode reset() has not given
        self._ended = False  # the teacher said no episode follows
        self._episode_start = self._percept.time if self._fresh else None

    def reset(self, seed=None, options=None):
        """Waits (answering each frame with a wait) for the teacher's next
        episode, unless one began since the last step; returns its first percept."""
        if seed is not None:
            self.np_random = np.random.default_rng(seed)
        since = self._percept.time
        if self._ended:
            raise TeachingEnded("the teacher has ended teaching: no episode follows")
        while not self._fresh:
            if self._percept.time - since > self.reset_timeout:
                raise TimeoutError(f"no episode began within {self.reset_timeout} simulated "
                                   "seconds: is a teacher connected?")
            self._turn(wait())
            if self._percept.teaching_ended:
                self._ended = True
                raise TeachingEnded("the teacher has ended teaching: no episode follows")
            if self._percept.episode_reset:
                self._fresh = True
                self._episode_start = self._percept.time
        self._fresh = False
        return self._percept, {"percept": self._percept, "episode_start": self._episode_start}

    def step(self, action):
        """Sends `action` (a wire.Command, or None to wait) as this frame's
        turn; returns the next frame."""
        self._fresh = False  # (an episode begun earlier is under way)
        reply = self._turn(action if action is not None else wait())
        percept = self._percept
        reward = float(sum(r.value for r in percept.rewards))
        terminated = truncated = False
        info = {"percept": percept, "reply": reply}
        if percept.episode_reset:
            if self._episode_start is not None:
                info["episode_seconds"] = percept.time - self._episode_start
                truncated = percept.episode_timed_out
                terminated = not truncated
            self._ended = percept.teaching_ended
            self._fresh = not self._ended
            self._episode_start = None if self._ended else percept.time
        elif (self._episode_start is not None and self.episode_seconds is not None and
              percept.time - self._episode_start > self.episode_seconds + self._grace()):
            # Its time is long up and no teacher ended it (the teacher may be
            # gone): over for the agent; reset() waits for the next.
            truncated = True
            info["episode_seconds"] = percept.time - self._episode_start
            self._episode_start = None
        info["episode_start"] = self._episode_start
        return percept, reward, terminated, truncated, info

    def render(self):
        return None

    @property
    def unwrapped(self):
        return self

    def close(self):
        self.client.close()

    def _grace(self):
        # What a teacher may take, after the time is up, to end the episode.
        return max(1.0, 10 * self.welcome.percept_period)

    def _turn(self, command):
        request_id = self.client.send(command)
        reply = self.client.await_reply(request_id)
        self._percept = self.client.next_percept()
        return reply
