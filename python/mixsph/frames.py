"""One output frame (docs/outputs.md, "Frame schema"): its time, step, schema version and
each phase's datasets as numpy arrays with their units.

A frame is read as data from outside, with the checks `mixsph inspect` and `mixsph
extract` make (io/frame_reader.cpp): a schema_version this package reads (1; a frame
without the attribute predates it and reads as 0), a finite time >= 0, a step >= 0, integer
ids with no id twice, and every other dataset floating-point with its group's particle
count and the schema's components. A dataset the schema does not name is read as it is.

What a frame says of the run that wrote it (its version and git revision, the resolved
config and its hash, dx, h, the dimension, the units of time and lengths) and each
group's own attributes (its smoothing length) are read where present: a frame written
before them has none, and reads as before.
"""
import math
from collections.abc import Mapping

import numpy as np

from .errors import FrameError

#: The frame schema versions this package reads (io/frame_writer.hpp, kFrameSchemaVersion).
SCHEMA_VERSIONS = (1,)
#: The groups a frame may hold, in the order mixsph writes them.
PHASES = ("water", "soil", "platen")
#: Components of each dataset the schema names (others are read as they are).
COMPONENTS = {"position": 2, "velocity": 2, "stress": 4, "pressure": 1, "pressure_excess": 1,
              "density": 1, "volume_fraction": 1, "plastic_strain": 1, "mass": 1, "normal": 2}
#: The root attributes that describe the run (io/frame_writer.cpp, write_provenance).
PROVENANCE = ("version", "git_revision", "config_sha256", "config_yaml", "dx", "h", "dimension",
              "time_units", "length_units")


def open_hdf5(path):
    """A frame or checkpoint opened read-only without HDF5's file locking, as mixsph opens
    them: on a file system without locks (NFS without lockd, Lustre without flock) a
    locking open fails."""
    import h5py
    return h5py.File(path, "r", locking=False)


def _text(value):
    return value.decode(errors="replace") if isinstance(value, bytes) else str(value)


def _attributes(obj, names=None):
    """{name: value} of an HDF5 object's attributes (those in `names`, or all): a string
    as str, a scalar number as float or int. They describe; a value of another kind (a
    damaged or foreign file) is left out rather than refusing the frame."""
    out = {}
    for name in (names if names is not None else list(obj.attrs)):
        try:
            if name not in obj.attrs:
                continue
            v = obj.attrs[name]
        except (OSError, KeyError, TypeError, ValueError):
            continue
        if isinstance(v, (bytes, str)):
            out[name] = _text(v)
        elif isinstance(v, np.generic) and v.dtype.kind in "iu":
            out[name] = int(v)
        elif isinstance(v, np.generic) and v.dtype.kind == "f":
            out[name] = float(v)
    return out


class Phase(Mapping):
    """One group of a frame (water, soil or platen) or of the walls' file, a mapping of
    its datasets: `phase["pressure"]` is the dataset as a numpy array (N, or N x
    components), `phase.units["pressure"]` its units ("" if the dataset has none),
    `phase.count` the number of particles, `phase.attrs` the group's attributes
    (`smoothing_length`, m; empty in a frame written before it)."""

    def __init__(self, name, count, fields, units, attrs=None):
        self.name = name
        self.count = count
        self.fields = fields
        self.units = units
        self.attrs = attrs or {}

    @property
    def smoothing_length(self):
        """h of the group's particles (m), None in a frame written before it."""
        return self.attrs.get("smoothing_length")

    def volume(self, dx=None):
        """Each particle's SPH volume m / (density volume_fraction) (m^2 per unit depth);
        for a frame written before `mass`, dx^2 (the lattice cell it started as), or
        None without dx."""
        if "mass" in self.fields and "density" in self.fields and "volume_fraction" in self.fields:
            return self.fields["mass"] / (self.fields["density"] * self.fields["volume_fraction"])
        return None if dx is None else np.full(self.count, dx * dx)

    def __getitem__(self, field):
        return self.fields[field]

    def __iter__(self):
        return iter(self.fields)

    def __len__(self):
        return len(self.fields)

    def __repr__(self):
        return "Phase(%r, %d particles: %s)" % (self.name, self.count, ", ".join(
            "%s [%s]" % (k, self.units.get(k, "")) for k in self.fields))


class Frame(Mapping):
    """A whole frame, a mapping of its phases by name (`frame["soil"]`, `"soil" in
    frame`), with `time` (s), `step`, `schema_version` (0: written before the attribute
    existed) and `path`; and what it says of the run that wrote it, each None in a frame
    written before it: `version`, `git_revision`, `config_sha256`, `config_yaml` (the
    resolved config's text; `config` as a dict), `dx` and `h` (m), `dimension`,
    `time_units`; `attrs` holds them all."""

    def __init__(self, path, time, step, schema_version, phases, attrs=None):
        self.path = path
        self.time = time
        self.step = step
        self.schema_version = schema_version
        self.phases = phases
        self.attrs = attrs or {}

    def __getattr__(self, name):
        if name in PROVENANCE:
            return self.__dict__.get("attrs", {}).get(name)
        raise AttributeError(name)

    @property
    def config(self):
        """The resolved config the frame was written under, as a dict (None in a frame
        written before it)."""
        if self.config_yaml is None:
            return None
        from .yaml_text import load
        return load(self.config_yaml)

    def __getitem__(self, phase):
        return self.phases[phase]

    def __iter__(self):
        return iter(self.phases)

    def __len__(self):
        return len(self.phases)

    def __repr__(self):
        return "Frame(t = %g s, step %d, %s)" % (self.time, self.step, ", ".join(
            "%s: %d" % (k, p.count) for k, p in self.phases.items()))


def _attribute(f, name, where):
    if name not in f.attrs:
        raise FrameError("%s: no '%s' attribute" % (where, name))
    return f.attrs[name]


def _time(f, where):
    time = float(_attribute(f, "time", where))
    if not math.isfinite(time) or time < 0:
        raise FrameError("%s: time %r is not a finite time >= 0" % (where, time))
    return time


def _header(f, where):
    """(time, step, schema_version) of an open frame, checked as read_frame checks them."""
    time = _time(f, where)
    step = int(_attribute(f, "step", where))
    version = 0
    if "schema_version" in f.attrs:
        version = int(f.attrs["schema_version"])
        if version not in SCHEMA_VERSIONS:
            raise FrameError("%s: schema_version %d (this package reads %s)"
                             % (where, version, ", ".join(map(str, SCHEMA_VERSIONS))))
    if step < 0:
        raise FrameError("%s: step %d is negative" % (where, step))
    return time, step, version


def _phase(group, name, where):
    import h5py
    where = "%s /%s" % (where, name)
    if "id" not in group or not isinstance(group["id"], h5py.Dataset):
        raise FrameError("%s/id: no such dataset" % where)
    ids = group["id"]
    if ids.ndim != 1:
        raise FrameError("%s/id: not one-dimensional" % where)
    if ids.dtype.kind not in "iu":
        raise FrameError("%s/id: not integers" % where)
    ids = ids[...]
    count = len(ids)
    ordered = np.sort(ids)
    twice = np.nonzero(ordered[1:] == ordered[:-1])[0]
    if len(twice):
        raise FrameError("%s/id: id %d appears more than once" % (where, ordered[twice[0]]))
    fields, units = {"id": ids}, {"id": _text(group["id"].attrs.get("units", ""))}
    for key in group:
        if key == "id":
            continue
        ds = group[key]
        here = "%s/%s" % (where, key)
        if not isinstance(ds, h5py.Dataset):
            raise FrameError("%s: not a dataset" % here)
        if ds.ndim < 1 or ds.ndim > 2 or ds.shape[0] != count:
            raise FrameError("%s: shape does not match count %d" % (here, count))
        if ds.dtype.kind != "f":
            raise FrameError("%s: not floating-point" % here)
        comps = ds.shape[1] if ds.ndim == 2 else 1
        want = COMPONENTS.get(key)
        if want and comps != want:
            raise FrameError("%s: %d component(s), the schema's is %d" % (here, comps, want))
        fields[key] = ds[...].astype(np.float64, copy=False)
        units[key] = _text(ds.attrs.get("units", ""))
    if "position" not in fields:
        raise FrameError("%s: no position dataset" % where)
    return Phase(name, count, fields, units, _attributes(group))


def read_frame(path):
    """The frame at `path`, whole; FrameError naming the frame and what when it cannot be
    read (damaged, not HDF5, or failing the schema's checks), FileNotFoundError when
    there is no such file."""
    where = "frame %s" % path
    try:
        with open_hdf5(path) as f:
            time, step, version = _header(f, where)
            phases = {name: _phase(f[name], name, where) for name in PHASES if name in f}
            attrs = _attributes(f, PROVENANCE)
    except (FrameError, FileNotFoundError):
        raise
    except (OSError, KeyError, ValueError, TypeError) as e:
        raise FrameError("%s: cannot read (damaged or not HDF5: %s)" % (where, e)) from e
    return Frame(path, time, step, version, phases, attrs)


def read_walls(path):
    """The wall particles of a run (DIR/walls.h5, written once per run: they do not
    move) as a Phase: `position`, `normal` (out of the fluid), `mass`. FrameError when
    the file cannot be read, FileNotFoundError when there is none (a run written before
    the file existed, or a case without walls)."""
    where = "walls %s" % path
    try:
        with open_hdf5(path) as f:
            if "walls" not in f:
                raise FrameError("%s: no /walls group" % where)
            return _phase(f["walls"], "walls", where)
    except (FrameError, FileNotFoundError):
        raise
    except (OSError, KeyError, ValueError, TypeError) as e:
        raise FrameError("%s: cannot read (damaged or not HDF5: %s)" % (where, e)) from e


def read_frame_time(path):
    """A frame's `time` attribute (s), finite and >= 0; FileNotFoundError if the file is
    gone, FrameError if it cannot be read."""
    where = "frame %s" % path
    try:
        with open_hdf5(path) as f:
            return _time(f, where)
    except (FrameError, FileNotFoundError):
        raise  # a frame gone since it was listed (a resume removes those after its checkpoint)
    except (OSError, KeyError, ValueError, TypeError) as e:
        raise FrameError("%s: cannot read (damaged or not HDF5: %s)" % (where, e)) from e
