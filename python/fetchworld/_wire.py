"""The protobuf module of proto/fetchworld.proto: generated into the package
when it is installed (setup.py runs protoc), or, in the source tree, the one
the CMake build generates (build/proto/python on sys.path)."""

try:
    from . import fetchworld_pb2 as wire
except ImportError:
    import fetchworld_pb2 as wire  # noqa: F401

__all__ = ["wire"]
