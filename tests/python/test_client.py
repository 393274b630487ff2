"""Tests python/fetchworld's wire client and raw environment against the real
simserver process: the handshake, lockstep steps, replies and rejections, a
bad frame, and a server that is not in lockstep. Run by ctest with Debian's python3:
    test_client.py SIMSERVER PYTHONPATH...
"""
import os
import subprocess
import sys
import time
import unittest

SIMSERVER = sys.argv.pop(1)
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, "..", "..", "python")] + sys.argv[1:]
del sys.argv[1:]

import fetchworld as fw  # noqa: E402
from fetchworld import wire  # noqa: E402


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
        env = fw.FetchWorldEnv(port=self.server.port)
        self.assertIn("goto", env.actions)
        first = env._percept
        percept = first
        for i in range(50):
            percept, reward, terminated, truncated, info = env.step(None)
            self.assertTrue(info["reply"].accepted)
            self.assertEqual(percept.frame, first.frame + i + 1)
            self.assertEqual(reward, 0.0)
            self.assertFalse(terminated or truncated)  # no teacher: no episode ends
        self.assertAlmostEqual(percept.time, first.time + 5.0, places=6)
        env.close()

    def test_a_rejected_command_says_why(self):
        env = fw.FetchWorldEnv(port=self.server.port)
        command = wire.Command()
        command.goto_.object = "no-such-id"
        *_, info = env.step(command)
        self.assertFalse(info["reply"].accepted)
        self.assertEqual(info["reply"].code, wire.REJECT_UNKNOWN_TARGET)
        reward = wire.Command()
        reward.reward.agent = "dog"
        reward.reward.value = 1
        *_, info = env.step(reward)
        self.assertEqual(info["reply"].code, wire.REJECT_NOT_ALLOWED)
        env.close()

    def test_with_no_teacher_reset_gives_up_rather_than_hang(self):
        env = fw.FetchWorldEnv(port=self.server.port, reset_timeout=3.0)
        with self.assertRaises(TimeoutError):
            env.reset()
        env.close()

    def test_a_bad_frame_gets_a_fatal_error(self):
        client = fw.Client(port=self.server.port)
        client.hello(wire.ROLE_OBSERVER, "bad")
        client._sock.sendall(b"\x00\x00\x00\x03\xff\xff\xff")
        with self.assertRaises(fw.ServerError):
            for _ in range(100):
                client.receive()
        client.close()


class RealTimeTest(unittest.TestCase):
    def test_the_environment_needs_lockstep(self):
        server = Server("--speed", "max")
        try:
            with self.assertRaisesRegex(ValueError, "lockstep"):
                fw.FetchWorldEnv(port=server.port)
        finally:
            self.assertEqual(server.stop(), 0)


if __name__ == "__main__":
    unittest.main(verbosity=2)
