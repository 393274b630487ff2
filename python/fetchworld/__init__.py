"""fetchworld: a Python client of the fetchworld simulation server, and its
agent slot as a Gymnasium environment.

    env = fetchworld.make(port=7000, curriculum="teacher/curricula/fetch.json")
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
"""

from ._wire import wire
from .client import PROTOCOL_MAJOR, PROTOCOL_MINOR, Client, ServerError, wait
from .env import FetchWorldEnv, TeachingEnded
from .spaces import Box, Discrete
from .wrappers import ObjectActions, ObjectObservation


def make(port, host="127.0.0.1", max_objects=8, max_avatars=2, words=(), **kwargs):
    """FetchWorldEnv with the default wrappers: ObjectActions(ObjectObservation(env))."""
    env = FetchWorldEnv(port, host=host, **kwargs)
    return ObjectActions(ObjectObservation(env, max_objects, max_avatars, words))


__all__ = ["Box", "Client", "Discrete", "FetchWorldEnv", "ObjectActions", "ObjectObservation",
           "PROTOCOL_MAJOR", "PROTOCOL_MINOR", "ServerError", "TeachingEnded", "make", "wait",
           "wire"]
