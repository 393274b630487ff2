"""Tests proto/python/fetchworld_client.py against the real simserver process:
the handshake, lockstep steps, replies and rejections, a bad frame, and the
random agent of docs/protocol.md. Run by ctest with Debian's python3:
    test_client.py SIMSERVER PYTHONPATH...
"""
import os
import subprocess
import sys
import time
import unittest

SIMSERVER = sys.argv.pop(1)
HERE = os.path.dirname(os.path.abspath(__file__))
CLIENT_DIR = os.path.join(HERE, "..", "..", "proto", "python")
sys.path[:0] = [CLIENT_DIR] + sys.argv[1:]
del sys.argv[1:]

import fetchworld_client as fw  # noqa: E402
import fetchworld_pb2 as wire  # noqa: E402


class Server:
    def __init__(self, *args):
        self.process = subprocess.Popen(
            [SIMSERVER, "--port", "0", "--log-level", "warn", *args],
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        line = self.process.stdout.readline()
        if not line.startswith("listening on"):
            raise RuntimeError("simserver did not start: " + line)
        self.port = int(line.rsplit(":", 1)[1])

    def stop(self):
        self.process.terminate()
        status = self.process.wait(timeout=10)
        self.process.stdout.close()
        return status


class ClientTest(unittest.TestCase):
    def setUp(self):
        self.server = Server("--lockstep", "--speed", "max")

    def tearDown(self):
        self.assertEqual(self.server.stop(), 0)

    def test_lockstep_steps_advance_one_frame_each(self):
        env = fw.LockstepEnv(port=self.server.port)
        self.assertIn("goto", env.actions)
        first = env.reset()
        percept = first
        for i in range(50):
            percept, reward, episode_started, info = env.step()
            self.assertTrue(info["reply"].accepted)
            self.assertEqual(percept.frame, first.frame + i + 1)
            self.assertEqual(reward, 0.0)
            self.assertFalse(episode_started)
        self.assertAlmostEqual(percept.time, first.time + 5.0, places=6)
        env.close()

    def test_a_rejected_command_says_why(self):
        env = fw.LockstepEnv(port=self.server.port)
        env.reset()
        command = wire.Command()
        command.goto_.object = "no-such-id"
        _, _, _, info = env.step(command)
        self.assertFalse(info["reply"].accepted)
        self.assertEqual(info["reply"].code, wire.REJECT_UNKNOWN_TARGET)
        reward = wire.Command()
        reward.reward.agent = "dog"
        reward.reward.value = 1
        _, _, _, info = env.step(reward)
        self.assertEqual(info["reply"].code, wire.REJECT_NOT_ALLOWED)
        env.close()

    def test_a_bad_frame_gets_a_fatal_error(self):
        client = fw.Client(port=self.server.port)
        client.hello(wire.ROLE_OBSERVER, "bad")
        client._sock.sendall(b"\x00\x00\x00\x03\xff\xff\xff")
        with self.assertRaises(fw.ServerError):
            for _ in range(100):
                client.receive()

    def test_the_readme_random_agent_runs(self):
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
        result = subprocess.run(
            [sys.executable, os.path.join(CLIENT_DIR, "random_agent.py"), str(self.server.port),
             "200"], capture_output=True, text=True, timeout=60, env=env)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertRegex(result.stdout, r"^frames \d+, reward ")


if __name__ == "__main__":
    unittest.main(verbosity=2)
