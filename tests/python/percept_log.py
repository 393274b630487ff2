"""An agent that only listens, for tests that pause it (SIGSTOP) while the
world runs on: prints one JSON line per percept (its frame, how many dropped
percepts it carries, the words heard, the rewards) until it hears "end".
    percept_log.py PORT PYTHONPATH...
"""
import json
import os
import sys
import time

PORT = int(sys.argv.pop(1))
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "..", "python")] + sys.argv[1:]

import fetchworld as fw  # noqa: E402
from fetchworld import wire  # noqa: E402

client = fw.Client(port=PORT, timeout=60)
client.hello(wire.ROLE_AGENT, "listener", wire.VISION_POLYGON)
print("joined", flush=True)
deadline = time.monotonic() + 60
while time.monotonic() < deadline:
    p = client.next_percept()
    heard = [h.text for h in p.heard]
    print(json.dumps({"frame": p.frame, "conflated": p.frames_conflated, "heard": heard,
                      "rewards": [r.value for r in p.rewards]}), flush=True)
    if "end" in heard:
        break
