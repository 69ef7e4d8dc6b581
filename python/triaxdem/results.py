"""Reading and checking the solver's HDF5 result files.

The output contract (what every result file must hold):

* root attributes: ``solver_version``, ``git_commit``, ``scene_yaml`` (the full
  scene text), ``scene_file``, ``status`` (str, ``"complete"``); ``seed``,
  ``threads``, ``steps`` (int); ``wall_time_s``, ``time_step_s`` (float);
  optionally ``scene_changes`` (str: the keys changed when the run was
  resumed with ``triax run --resume-changed``);
* ``/series``: 1-D float64 datasets of one common length, each with a string
  attribute ``unit`` (:data:`SERIES_UNITS` lists the required ones; extra
  datasets such as ``D_plastic_slide`` or ``stage`` may exist);
* ``/snapshots/<k>`` for k = 0, 1, 2, ...: attributes ``eps1``, ``time``,
  ``step``, ``box_min``, ``box_max`` (wall positions, 3-vectors, m) and the
  per-body and per-contact datasets of :data:`BODY_DATASETS` and
  :data:`CONTACT_DATASETS`. In ``contact_bodies`` an id of -1 .. -6 is a wall.

Command line: ``python -m triaxdem.results check FILE...`` prints the
violations of each file and exits with status 1 if there are any.
"""

from __future__ import annotations

import argparse
import numbers
import sys

import h5py
import numpy as np

#: Root attributes and their kinds.
ROOT_ATTRS = {
    "solver_version": "str",
    "git_commit": "str",
    "scene_yaml": "str",
    "scene_file": "str",
    "seed": "int",
    "threads": "int",
    "wall_time_s": "float",
    "steps": "int",
    "time_step_s": "float",
    "status": "str",
}

#: Required series and their units. Conventions: strains are fractions,
#: ``eps1`` and the stresses are compression positive, ``epsv`` is dilation
#: positive; sigma1 acts along z, sigma2 along x, sigma3 along y.
SERIES_UNITS = {
    "time": "s",
    "step": "1",
    "eps1": "1",
    "epsv": "1",
    "sigma1": "Pa",
    "sigma2": "Pa",
    "sigma3": "Pa",
    "void_ratio": "1",
    "void_ratio_interior": "1",
    "n_contacts": "1",
    "coordination": "1",
    "E_el_normal": "J",
    "E_el_shear": "J",
    "E_el_roll": "J",
    "E_kin_trans": "J",
    "E_kin_rot": "J",
    "D_plastic": "J",
    "D_damping": "J",
    "W_boundary": "J",
}

#: Series written with membranes only (walls.lateral: membranes): the rings'
#: hoop stress, the membrane correction that sigma2 and sigma3 then include,
#: and the count of grains out of the membrane tube.
MEMBRANE_SERIES_UNITS = {"membrane_hoop_stress": "Pa", "membrane_escaped_grains": "1"}

#: Series that are counts or indexes, written as int64 (the others float64).
INTEGER_SERIES = {"step", "stage", "n_contacts", "n_wall_contacts", "membrane_escaped_grains"}

#: Snapshot datasets per body (N rows) and per contact (M rows): trailing shape.
BODY_DATASETS = {"position": (3,), "radius": (), "velocity": (3,), "angular_velocity": (3,)}
CONTACT_DATASETS = {
    "contact_bodies": (2,),
    "contact_normal_force": (3,),
    "contact_shear_force": (3,),
    "contact_point": (3,),
}
SNAPSHOT_SCALAR_ATTRS = ("eps1", "time", "step")
SNAPSHOT_VECTOR_ATTRS = ("box_min", "box_max")
N_WALLS = 6


# --------------------------------------------------------------------------- reading


def _plain(value):
    """An HDF5 attribute as a plain Python value (str, int, float or ndarray)."""
    if isinstance(value, (bytes, np.bytes_)):
        return value.decode("utf-8")
    if isinstance(value, np.ndarray) and value.shape in ((), (1,)) and value.dtype.kind in "SUOifu":
        return _plain(value.reshape(-1)[0])
    if isinstance(value, np.generic):
        return value.item()
    return value


def load_attrs(path) -> dict:
    """Root attributes of a result file as plain Python values."""
    with h5py.File(path, "r") as f:
        return {name: _plain(value) for name, value in f.attrs.items()}


def load_series(path) -> dict[str, np.ndarray]:
    """All datasets of ``/series`` (required and optional) as float64 arrays."""
    with h5py.File(path, "r") as f:
        return {name: np.asarray(ds[()], dtype=float) for name, ds in f["series"].items()}


LOADING_STAGE = 2  # /series stage column: 0 preparation, 1 friction switch, 2 loading


def load_loading(path) -> dict[str, np.ndarray]:
    """The rows of ``/series`` recorded during loading (stage 2)."""
    s = load_series(path)
    keep = s["stage"] == LOADING_STAGE
    return {k: v[keep] for k, v in s.items()}


def series_units(path) -> dict[str, str]:
    """The ``unit`` attribute of each dataset of ``/series``."""
    with h5py.File(path, "r") as f:
        return {name: _plain(ds.attrs.get("unit", "")) for name, ds in f["series"].items()}


def _snapshot_keys(group) -> list[int]:
    return sorted(int(name) for name in group if name.isdigit())


def list_snapshots(path) -> list[tuple[int, float]]:
    """``(k, eps1)`` of every snapshot, in order of k."""
    with h5py.File(path, "r") as f:
        if "snapshots" not in f:
            return []
        group = f["snapshots"]
        return [(k, float(_plain(group[str(k)].attrs["eps1"]))) for k in _snapshot_keys(group)]


def load_snapshot(path, k: int) -> dict:
    """Snapshot k: its datasets as arrays, plus ``eps1``, ``time``, ``step``
    (floats/int), ``box_min``, ``box_max`` (3-vectors) and ``k``."""
    with h5py.File(path, "r") as f:
        group = f["snapshots"][str(int(k))]
        snap = {name: np.asarray(ds[()]) for name, ds in group.items()}
        for name in SNAPSHOT_SCALAR_ATTRS:
            snap[name] = _plain(group.attrs[name])
        for name in SNAPSHOT_VECTOR_ATTRS:
            snap[name] = np.asarray(group.attrs[name], dtype=float).reshape(3)
    snap["k"] = int(k)
    return snap


# --------------------------------------------------------------------------- checking


def _kind_ok(value, kind: str) -> bool:
    value = _plain(value)
    if kind == "str":
        return isinstance(value, str)
    if isinstance(value, bool):
        return False
    if kind == "int":
        return isinstance(value, numbers.Integral)
    return isinstance(value, numbers.Real)  # float: an integer value is accepted


def _check_root(f, out: list[str]) -> None:
    for name, kind in ROOT_ATTRS.items():
        if name not in f.attrs:
            out.append(f"/: missing root attribute '{name}'")
        elif not _kind_ok(f.attrs[name], kind):
            out.append(f"/: root attribute '{name}' is not of kind {kind} (got {_plain(f.attrs[name])!r})")
    status = _plain(f.attrs.get("status", "complete"))
    if isinstance(status, str) and status != "complete":
        out.append(f"/: root attribute 'status' is '{status}', expected 'complete'")


def _group(f, name, out: list[str]):
    """The root group `name`, or None after noting that it is missing."""
    if name not in f or not isinstance(f[name], h5py.Group):
        out.append(f"/{name}: missing group")
        return None
    return f[name]


def _check_series(f, out: list[str]) -> None:
    group = _group(f, "series", out)
    if group is None:
        return
    for name in SERIES_UNITS:
        if name not in group:
            out.append(f"/series/{name}: missing dataset")
    lengths = {}
    for name, ds in group.items():
        where = f"/series/{name}"
        if not isinstance(ds, h5py.Dataset):
            out.append(f"{where}: not a dataset")
            continue
        if ds.ndim != 1:
            out.append(f"{where}: expected 1-D, got shape {ds.shape}")
            continue
        lengths[name] = ds.shape[0]
        expected = np.int64 if name in INTEGER_SERIES else np.float64
        if ds.dtype != expected:
            out.append(f"{where}: dtype {ds.dtype}, expected {np.dtype(expected)}")
        if "unit" not in ds.attrs:
            out.append(f"{where}: missing 'unit' attribute")
        else:
            unit = _plain(ds.attrs["unit"])
            if not isinstance(unit, str):
                out.append(f"{where}: 'unit' attribute is not a string")
            elif name in SERIES_UNITS and unit != SERIES_UNITS[name]:
                out.append(f"{where}: unit '{unit}', expected '{SERIES_UNITS[name]}'")
        if ds.dtype.kind in "fiu":
            values = ds[()]
            bad = np.count_nonzero(~np.isfinite(values))
            if bad:
                out.append(f"{where}: {bad} non-finite value(s)")
    if lengths:
        counts = list(lengths.values())
        ref = "time" if "time" in lengths else max(lengths, key=lambda n: counts.count(lengths[n]))
        for name, n in lengths.items():
            if n != lengths[ref]:
                out.append(f"/series/{name}: length {n} differs from /series/{ref} length {lengths[ref]}")
    if "time" in lengths and lengths["time"] > 1 and group["time"].dtype.kind == "f":
        t = group["time"][()]
        if np.any(np.diff(t) < 0):
            out.append("/series/time: decreases")


def _check_snapshot(group, where: str, out: list[str]) -> None:
    for name in SNAPSHOT_SCALAR_ATTRS:
        if name not in group.attrs:
            out.append(f"{where}: missing attribute '{name}'")
    for name in SNAPSHOT_VECTOR_ATTRS:
        if name not in group.attrs:
            out.append(f"{where}: missing attribute '{name}'")
        elif np.shape(group.attrs[name]) != (3,):
            out.append(f"{where}: attribute '{name}' has shape {np.shape(group.attrs[name])}, expected (3,)")
    if all(np.shape(group.attrs.get(n, ())) == (3,) for n in SNAPSHOT_VECTOR_ATTRS):
        if not np.all(np.asarray(group.attrs["box_max"]) > np.asarray(group.attrs["box_min"])):
            out.append(f"{where}: box_max is not above box_min")

    def rows(table, count_from):
        n = None
        if count_from in group and isinstance(group[count_from], h5py.Dataset):
            n = group[count_from].shape[0] if group[count_from].ndim else None
        for name, tail in table.items():
            if name not in group:
                out.append(f"{where}/{name}: missing dataset")
                continue
            ds = group[name]
            expected = (n,) + tail if n is not None else None
            if expected is None or ds.shape != expected:
                out.append(f"{where}/{name}: shape {ds.shape}, expected (N,)+{tail} with N={n}")
                continue
            kind = "iu" if name == "contact_bodies" else "f"
            if ds.dtype.kind not in kind:
                wanted = "integer" if kind == "iu" else "float"
                out.append(f"{where}/{name}: dtype {ds.dtype}, expected {wanted}")
            elif kind == "f" and not np.all(np.isfinite(ds[()])):
                out.append(f"{where}/{name}: non-finite value(s)")
        return n

    n_bodies = rows(BODY_DATASETS, "radius")
    rows(CONTACT_DATASETS, "contact_bodies")
    cb = group.get("contact_bodies")
    if n_bodies is not None and isinstance(cb, h5py.Dataset) and cb.ndim == 2 and cb.dtype.kind in "iu":
        ids = cb[()]
        if ids.size and (ids.min() < -N_WALLS or ids.max() >= n_bodies):
            out.append(f"{where}/contact_bodies: ids outside [-{N_WALLS}, {n_bodies - 1}]")


def _check_snapshots(f, out: list[str]) -> None:
    group = _group(f, "snapshots", out)
    if group is None:
        return
    names = list(group)
    odd = [n for n in names if not n.isdigit()]
    if odd:
        out.append(f"/snapshots: group names not integers: {odd}")
    keys = _snapshot_keys(group)
    if keys != list(range(len(keys))):
        out.append(f"/snapshots: keys {keys} are not 0..{len(keys) - 1}")
    for k in keys:
        _check_snapshot(group[str(k)], f"/snapshots/{k}", out)


def check_contract(path) -> list[str]:
    """Violations of the output contract, as readable lines ``"<hdf5 path>: problem"``.

    An empty list means the file satisfies the contract. Checked: root
    attributes (presence, kind, ``status == "complete"``); each required
    series (presence, 1-D, float64, ``unit`` present and as required);
    every series (common length, finite values, non-decreasing ``time``);
    snapshots (keys 0..n-1, attributes, dataset shapes against N bodies and
    M contacts, dtypes, finite values, contact body ids within range).
    """
    out: list[str] = []
    try:
        f = h5py.File(path, "r")
    except OSError as err:
        return [f"/: cannot open as HDF5 ({err})"]
    with f:
        _check_root(f, out)
        _check_series(f, out)
        _check_snapshots(f, out)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m triaxdem.results", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    check = sub.add_parser("check", help="check result files against the output contract")
    check.add_argument("files", nargs="+", metavar="FILE")
    args = parser.parse_args(argv)
    failed = False
    for path in args.files:
        violations = check_contract(path)
        failed |= bool(violations)
        if violations:
            for line in violations:
                print(f"{path}: {line}")
        else:
            print(f"{path}: ok")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
