"""A Gymnasium-style random agent: random_agent.py PORT [EPISODES]."""
import sys

import fetchworld

port, episodes = int(sys.argv[1]), int(sys.argv[2]) if len(sys.argv) > 2 else 3
env = fetchworld.make(port=port)
for episode in range(episodes):
    obs, info = env.reset(seed=episode)
    total, terminated, truncated = 0.0, False, False
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        total += reward
    end = "time limit" if truncated else "ended"
    print(f"episode {episode + 1}: reward {total}, {info['episode_seconds']:.1f} s, {end}")
env.close()
