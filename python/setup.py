"""pip install ./python (with --no-build-isolation: nothing is downloaded;
setuptools, numpy and protobuf come from Debian: python3-setuptools,
python3-numpy, python3-protobuf). Building runs protoc (protobuf-compiler)
on ../proto/fetchworld.proto into the package, so that the wire module is
generated from the same file as the server's, never committed."""

import os
import subprocess

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = os.path.dirname(os.path.abspath(__file__))
PROTO_DIR = os.path.join(HERE, "..", "proto")


class BuildWithProto(build_py):
    def run(self):
        super().run()
        out = os.path.join(self.build_lib, "fetchworld")
        os.makedirs(out, exist_ok=True)
        subprocess.run(["protoc", f"--proto_path={PROTO_DIR}", f"--python_out={out}",
                        os.path.join(PROTO_DIR, "fetchworld.proto")], check=True)


setup(
    name="fetchworld",
    version="0.1.0",
    description="A client of the fetchworld simulation server, and its agent slot as a "
                "Gymnasium environment",
    packages=["fetchworld"],
    python_requires=">=3.9",
    install_requires=["numpy", "protobuf"],
    cmdclass={"build_py": BuildWithProto},
)
