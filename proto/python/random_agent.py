"""A random agent for simserver --lockstep: python3 random_agent.py PORT [STEPS]."""
import random
import sys

import fetchworld_client as fw
import fetchworld_pb2 as wire

env = fw.LockstepEnv(port=int(sys.argv[1]), name="random")
percept, total = env.reset(), 0.0
for _ in range(int(sys.argv[2]) if len(sys.argv) > 2 else 1000):
    command, seen = wire.Command(), list(percept.objects) + list(percept.avatars)
    action = random.choice(["goto", "turn", "lift", "drop", "bark", "sit"])
    if action == "goto" and seen:
        command.goto_.object = random.choice(seen).id  # an object's or an avatar's id
    elif action == "turn":
        command.turn.angle = random.uniform(-3, 3)
    elif action == "lift" and percept.objects:
        command.lift.point.CopyFrom(random.choice(percept.objects).position)
    else:
        getattr(command, action if action in ("drop", "bark", "sit") else "wait").SetInParent()
    percept, reward, episode_started, info = env.step(command)
    total += reward
print(f"frames {percept.frame}, reward {total}")
