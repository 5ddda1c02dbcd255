"""Helpers shared by the system tests: where the binary and sources are, small file I/O."""
import os

BIN = os.environ["MIXSPH_BIN"]
SRC = os.environ["MIXSPH_SOURCE_DIR"]


def slurp(path, mode="r"):
    with open(path, mode) as f:
        return f.read()


def spit(path, data, mode="w"):
    with open(path, mode) as f:
        f.write(data)


def text(value):
    """An HDF5 string attribute as str (h5py gives fixed-length strings as bytes)."""
    return value.decode() if isinstance(value, bytes) else str(value)
