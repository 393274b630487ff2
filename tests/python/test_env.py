"""Tests python/fetchworld's Gymnasium environment with the real simserver,
teacher-bot and a curriculum (tests/data/gym-fetch.json: six episodes of 5
simulated seconds): the 5-tuple, reset beginning the teacher's next episode,
the spaces, and terminated/truncated exactly at the teacher's episode ends
(its episode log). And the package installed with pip into a fresh virtual
environment runs the random agent of python/examples. Run by ctest:
    test_env.py BUILD_DIR SOURCE_DIR
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

BUILD, SOURCE = os.path.abspath(sys.argv.pop(1)), os.path.abspath(sys.argv.pop(1))
sys.path[:0] = [os.path.join(SOURCE, "python"), os.path.join(BUILD, "proto", "python")]

import numpy as np  # noqa: E402

import fetchworld  # noqa: E402

CURRICULUM = os.path.join(SOURCE, "tests", "data", "gym-fetch.json")


class Run:
    """simserver (lockstep) waiting for an agent and teacher-bot with the curriculum."""

    def __init__(self, work):
        self.token = os.path.join(work, "token")
        with open(self.token, "w") as f:
            f.write("test-token-0123456789")
        self.server = subprocess.Popen(
            [os.path.join(BUILD, "simserver", "simserver"), "--port", "0", "--lockstep",
             "--speed", "max", "--wait-clients", "2", "--seed", "1", "--teacher-token-file",
             self.token, "--log-level", "warn"],
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        line = self.server.stdout.readline()
        if not line.startswith("listening on"):
            raise RuntimeError("simserver did not start: " + line)
        self.port = int(line.rsplit(":", 1)[1])
        self.log = os.path.join(work, "episodes.jsonl")
        self.teacher = None

    def start_teacher(self):
        self.teacher = subprocess.Popen(
            [os.path.join(BUILD, "teacher", "teacher-bot"), "--port", str(self.port), "--seed", "1",
             "--curriculum", CURRICULUM, "--token-file", self.token, "--log", self.log,
             "--log-level", "warn"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    def episodes(self):
        self.teacher.wait(timeout=60)
        with open(self.log) as f:
            return [json.loads(line) for line in f if line.strip()]

    def stop(self):
        if self.teacher and self.teacher.poll() is None:
            self.teacher.terminate()
            self.teacher.wait(timeout=10)
        self.server.terminate()
        status = self.server.wait(timeout=10)
        self.server.stdout.close()
        return status


class EnvironmentTest(unittest.TestCase):
    def setUp(self):
        self.work = tempfile.mkdtemp(prefix="fetchworld-gym-")
        self.run = Run(self.work)

    def tearDown(self):
        self.assertEqual(self.run.stop(), 0)
        shutil.rmtree(self.work)

    def test_episodes_end_exactly_where_the_teacher_ends_them(self):
        env = fetchworld.make(port=self.run.port, reset_timeout=20)
        self.run.start_teacher()
        space, actions = env.observation_space, env.action_space
        self.assertEqual(len(space.shape), 1)
        self.assertIn("lift object 0", env.names)
        self.assertIn("goto avatar 0", env.names)
        self.assertEqual(actions.n, len(env.names))
        ends = []
        for episode in range(6):
            obs, info = env.reset(seed=episode)
            self.assertIsInstance(obs, np.ndarray)
            self.assertTrue(space.contains(obs))
            self.assertTrue(info["percept"].episode_reset)  # the frame the teacher began it
            start = info["percept"].time
            total, terminated, truncated = 0.0, False, False
            while not (terminated or truncated):
                action = actions.sample()
                self.assertTrue(actions.contains(action))
                result = env.step(action)
                self.assertEqual(len(result), 5)
                obs, reward, terminated, truncated, info = result
                self.assertTrue(space.contains(obs))
                self.assertIsInstance(reward, float)
                self.assertIsInstance(terminated, bool)
                self.assertIsInstance(truncated, bool)
                self.assertIn("percept", info)
                total += reward
            # The end is the teacher's next reset, in this step's frame.
            self.assertTrue(info["percept"].episode_reset)
            self.assertAlmostEqual(info["episode_seconds"], info["percept"].time - start, places=6)
            ends.append((info["episode_seconds"], terminated, truncated, total))
        episodes = self.run.episodes()
        self.assertEqual(len(episodes), 6)
        period = env.welcome.percept_period
        for (lasted, terminated, truncated, total), logged in zip(ends, episodes):
            # The teacher times an episode from its throw, the frame after the
            # reset, and resets the frame after it ended: the same frames.
            self.assertAlmostEqual(lasted, logged["sim_seconds"] + 2 * period, places=6)
            timed_out = not logged["success"] and logged["sim_seconds"] > 5.0 - period / 2
            self.assertEqual(truncated, timed_out)
            self.assertEqual(terminated, not timed_out)
            self.assertAlmostEqual(total, logged["reward"], places=6)
        # The teacher is done, and says so: no seventh episode begins.
        self.assertTrue(info["percept"].teaching_ended)
        with self.assertRaises(fetchworld.TeachingEnded):
            env.reset()
        env.close()


class InstallTest(unittest.TestCase):
    def test_pip_installs_the_package_and_the_random_agent_runs(self):
        work = tempfile.mkdtemp(prefix="fetchworld-pip-")
        run = Run(work)
        try:
            # A copy: pip builds in the tree it is given.
            shutil.copytree(os.path.join(SOURCE, "python"), os.path.join(work, "src", "python"),
                            ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"))
            shutil.copytree(os.path.join(SOURCE, "proto"), os.path.join(work, "src", "proto"))
            venv = os.path.join(work, "venv")
            subprocess.run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", venv],
                           check=True)
            python = os.path.join(venv, "bin", "python")
            pip = subprocess.run([python, "-m", "pip", "install", "--no-index",
                                  "--no-build-isolation", os.path.join(work, "src", "python")],
                                 capture_output=True, text=True, timeout=300)
            self.assertEqual(pip.returncode, 0, pip.stdout + pip.stderr)
            # Away from the source tree, with nothing on PYTHONPATH: the installed package.
            clean = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
            agent = subprocess.Popen(
                [python, os.path.join(SOURCE, "python", "examples", "random_agent.py"),
                 str(run.port), "2"],
                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=work, env=clean)
            run.start_teacher()
            out, err = agent.communicate(timeout=120)
            self.assertEqual(agent.returncode, 0, err)
            self.assertRegex(out, r"episode 1: reward [-0-9.]+, [0-9.]+ s, (time limit|ended)\n"
                                  r"episode 2: ")
        finally:
            self.assertEqual(run.stop(), 0)
            shutil.rmtree(work)


if __name__ == "__main__":
    unittest.main(verbosity=2)
