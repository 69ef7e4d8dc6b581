"""The reproduction on record: a compact, committed copy of one scale's results
under reproduction/<scale>/, so that a fresh clone shows the numbers with no run.

    python -m triaxdem.record add --scale fast      # results/fast -> reproduction/fast
    python -m triaxdem.record show --scale fast     # what the record holds
    python -m triaxdem.record check --scale fast    # size cap, files against the manifest
    python -m triaxdem.record draw --scale fast     # its figures and page layout, from its own files
    python -m triaxdem.record readme-status         # the README's Status table, from every record

(the workflow's `record` target runs `add` for its scale). The record holds:

* ``runs.csv``: one row per run (study, case, the solver commit and version
  that made it, the machine, seed, grains, e0 interior and box, steps, wall
  time, threads, the loading's scalars of :func:`triaxdem.summary.scalars`,
  digests of its scene text and of its series' bits, and which run an
  identical scene's result copies);
* ``runs/<study>/<case>/result.h5``: the run's root attributes and its
  ``/series`` (gzip), no snapshots, laid out as results/<scale>/ is: the
  figure scripts read it as they read a result file, so every series-based
  figure can be redrawn from the record alone (``figures/fig02_void_ratio.py
  -o fig02.png reproduction/fast/runs/void_ratio/*/result.h5``);
* ``report.md`` (the scale's report page, its links pointing into the record),
  ``figures/`` and ``tables/`` (the page's PNGs, at most 1600 px wide; no PDF),
  ``scorecard.csv``, ``scorecard_claims.csv``, ``table2_study_results.csv``;
* ``record.json``: the scorecard's headline, the runs and commits it holds,
  whether it mixes commits, and when each sitting added what;
* drawn from these files by ``draw`` (``add`` runs it too):
  ``figures/scorecard.png`` (figures/scorecard_figure.py, from scorecard.csv;
  it heads report.md, with a short table per study) and ``figures/readme.png``
  (figures/readme_figure.py: the README's picture, from the dense and loose
  C6 runs where the record holds them).

A record grows over sittings: ``add`` keeps the runs it holds and adds or
replaces from results/<scale>/ what is new. It refuses (exit 2, nothing
written) a result whose scene text is the same as a recorded run's but whose
series bits differ: the two solver builds disagree, and mixing them would
make the record's numbers depend on which sitting ran what. The report page,
scorecard and figures are taken from results/<scale>/ only when its report
(or, for a scale run in part, its page of the runs so far, report_so_far.md)
lists every run the record then holds (otherwise the earlier ones are kept).
It also refuses a run made by a binary that names no commit it was built
from (``git_commit`` "unknown", or "<commit>-dirty": the solver's sources
differed from that commit) unless ``--allow-dirty`` says so; record.json then
lists such runs under ``dirty``.
"""

from __future__ import annotations

import argparse
import csv
import datetime
import hashlib
import json
import os
import platform
import re
import shutil
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np

from . import summary
from .carry import replace_directory

REPO = Path(__file__).resolve().parents[2]
SIZE_CAP_BYTES = 20 * 1024 * 1024  # per scale (the project's rule for reproduction/<scale>/)
PNG_MAX_WIDTH_PX = 1600
MANIFEST_COLUMNS = (
    "study",
    "case",
    "git_commit",
    "solver_version",
    "machine",
    "seed",
    "grains",
    "e0_interior",
    "e0_box",
    "steps",
    "wall_time_s",
    "threads",
    "phi_max_deg",
    "eps1_at_peak",
    "phi_cr_deg",
    "psi_deg",
    "E_MPa",
    "nu",
    "coordination_start",
    "coordination_end",
    "energy_closure",
    "lateral_stray",
    "eps1_reached",
    "scene_sha1",
    "series_sha1",
    "copy_of",
    "recorded",
)


class RecordError(Exception):
    """A result the record refuses, with the file and the reason."""


def _text(v):
    return v.decode() if isinstance(v, bytes) else v


def series_digest(path) -> str:
    """SHA-1 of a result's /series: every dataset's name, dtype and bytes."""
    h = hashlib.sha1()
    with h5py.File(path, "r") as f:
        for name in sorted(f["series"]):
            a = np.ascontiguousarray(f["series"][name][()])
            h.update(name.encode() + b"\0" + str(a.dtype).encode() + b"\0" + a.tobytes())
    return h.hexdigest()


def scene_digest(path) -> str:
    with h5py.File(path, "r") as f:
        return hashlib.sha1(_text(f.attrs["scene_yaml"]).encode()).hexdigest()


def this_machine() -> str:
    """CPU model and logical CPUs of the machine running this (Linux)."""
    model = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{model}, {os.cpu_count()} logical CPUs"


def write_compact(result: Path, out: Path) -> None:
    """The result's root attributes and /series (gzip, shuffled) in `out`,
    written to a temporary file and renamed."""
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=out.parent, suffix=".tmp")
    os.close(fd)
    try:
        # libver latest: the compact B-trees of HDF5 1.10 (a third of the size
        # for a few hundred rows of 27 series)
        with h5py.File(result, "r") as src, h5py.File(tmp, "w", libver="latest") as dst:
            for k, v in src.attrs.items():
                dst.attrs[k] = v
            g = dst.create_group("series")
            for name, ds in src["series"].items():
                d = g.create_dataset(name, data=ds[()], compression="gzip", compression_opts=9, shuffle=True)
                for k, v in ds.attrs.items():
                    d.attrs[k] = v
            dst.create_group("snapshots")  # kept out of the record: an empty group
            _write_maps(result, dst)
        os.chmod(tmp, 0o644)
        os.replace(tmp, out)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def _write_maps(result: Path, dst: h5py.File) -> None:
    """The whole mid-section void-ratio map of each snapshot (a few hundred
    cells each), so that the scorecard's map quantities can be had from the
    record, which keeps no snapshots (triaxdem.scorecard.MAPS_GROUP)."""
    from . import scorecard

    try:
        maps = scorecard.midsection_maps(result)
    except (scorecard.NotMeasurable, ValueError, KeyError):
        return  # no snapshots, or a scene without a grading: nothing to keep
    for m in maps:
        g = dst.require_group(f"{scorecard.MAPS_GROUP}/{m['k']}")
        for name in ("centres_u", "centres_v", "e_map"):
            g.create_dataset(name, data=np.asarray(m[name], dtype=float), compression="gzip", compression_opts=9)
        g.attrs["eps1"] = float(m["eps1"])
        g.attrs["box_min"] = np.asarray(m["box_min"], dtype=float)
        g.attrs["box_max"] = np.asarray(m["box_max"], dtype=float)
        g.attrs["d50_m"] = float(m["d50_m"])


def has_maps(path: Path) -> bool:
    from . import scorecard

    with h5py.File(path, "r") as f:
        return scorecard.MAPS_GROUP in f


def has_snapshots(path: Path) -> bool:
    with h5py.File(path, "r") as f:
        return len(f.get("snapshots", {})) > 0


def run_row(result: Path, study: str, case: str, recorded: str) -> dict:
    with h5py.File(result, "r") as f:
        a = {k: _text(v) for k, v in f.attrs.items()}
    v = summary.scalars(result)
    row = {
        "study": study,
        "case": case,
        "git_commit": a.get("git_commit", ""),
        "solver_version": a.get("solver_version", ""),
        "machine": a.get("machine") or f"{this_machine()} (the recording machine: the file names none)",
        "seed": int(a.get("seed", 0)),
        "grains": v["grains"],
        "e0_interior": v["e0_interior"],
        "e0_box": v["e0_box"],
        "steps": v["steps"],
        "wall_time_s": v["wall_time_s"],
        "threads": int(a.get("threads", 0)),
        "scene_sha1": scene_digest(result),
        "series_sha1": series_digest(result),
        "copy_of": "",
        "recorded": recorded,
    }
    for k in MANIFEST_COLUMNS:
        if k not in row:
            row[k] = v.get(k)
    return row


def read_manifest(record: Path) -> dict[tuple[str, str], dict]:
    path = record / "runs.csv"
    if not path.exists():
        return {}
    with open(path, newline="") as fh:
        return {(r["study"], r["case"]): r for r in csv.DictReader(fh)}


def result_files(results: Path) -> dict[tuple[str, str], Path]:
    """results/<scale>/<study>/<case>/result.h5 of the finished runs."""
    out = {}
    for p in sorted(results.glob("*/*/result.h5")):
        with h5py.File(p, "r") as f:
            if _text(f.attrs.get("status", "")) != "complete":
                continue
        out[(p.parent.parent.name, p.parent.name)] = p
    return out


def _mark_copies(rows: dict) -> None:
    """copy_of: the first run (in study/case order) with the same scene and bits."""
    first = {}
    for key in sorted(rows):
        r = rows[key]
        owner = first.setdefault((r["scene_sha1"], r["series_sha1"]), key)
        r["copy_of"] = "" if owner == key else f"{owner[0]}/{owner[1]}"


def _check_consistent(rows: dict, sources: dict) -> None:
    """One scene, one set of bits: refuse a record whose runs of one scene text
    disagree in their series (different solver builds)."""
    by_scene = {}
    for key in sorted(rows):
        by_scene.setdefault(rows[key]["scene_sha1"], []).append(key)
    for keys in by_scene.values():
        bits = {rows[k]["series_sha1"] for k in keys}
        if len(bits) > 1:
            a, b = keys[0], next(k for k in keys if rows[k]["series_sha1"] != rows[keys[0]]["series_sha1"])
            where = sources.get(b) or sources.get(a) or f"{b[0]}/{b[1]}"
            raise RecordError(
                f"{where}: the same scene as {a[0]}/{a[1]} (commit {rows[a]['git_commit']}) gives other bits "
                f"(commit {rows[b]['git_commit']}): rerun them with one build, or `add --replace` after "
                "rerunning all of them"
            )


def _resized_png(src: Path, dst: Path) -> None:
    from PIL import Image

    dst.parent.mkdir(parents=True, exist_ok=True)
    with Image.open(src) as im:
        if im.width > PNG_MAX_WIDTH_PX:
            im = im.resize((PNG_MAX_WIDTH_PX, round(im.height * PNG_MAX_WIDTH_PX / im.width)), Image.LANCZOS)
        im.save(dst, optimize=True)


#: The pages a record takes, in order: the scale's report, else the page of
#: the runs finished so far (rule report_so_far).
PAGES = ("report.md", "report_so_far.md")


def _source_page(results: Path, rows: dict) -> Path | None:
    """The first of PAGES under `results` that lists every run of `rows`."""
    for name in PAGES:
        page = results / name
        if page.exists() and all(f"({s}/{c}/result.h5)" in page.read_text() for s, c in rows):
            return page
    return None


def _page(results: Path, record: Path, page: Path | None) -> str | None:
    """The report page (`_source_page`'s) with its links into the record, its
    PNGs copied; None when no page under `results` lists every run."""
    if page is None:
        return None
    text = page.read_text()
    for png in sorted(set(re.findall(r"\]\(((?:figures|tables)/[^)]+\.png)\)", text))):
        if (results / png).exists():
            _resized_png(results / png, record / png)
    text = re.sub(r"\(([\w.-]+)/([\w.-]+)/result\.h5\)", r"(runs/\1/\2/result.h5)", text)
    text = re.sub(r"\]\(((?:figures|tables)/[^)]+)\.pdf\)", r"](\1.png)", text)
    return text


def partial_scorecard(results: Path, out: Path) -> tuple[str, int]:
    """The scorecard of the finished runs under `results` (triaxdem.scorecard;
    snapshot-based rows need the results' snapshots), written as CSVs into
    `out`; its headline and the number of rows."""
    from . import scorecard

    library = results / "figures" / "shape_library.h5"
    numbers, claims = scorecard.build(scorecard.collect_results(results), library if library.exists() else None)
    scorecard.write_csv(numbers, out / "scorecard.csv")
    scorecard.write_csv(claims, out / "scorecard_claims.csv", scorecard.CLAIM_CSV_COLUMNS)
    return headline(scorecard.markdown_section(numbers, claims, results.name)), len(numbers)


def headline(report_text: str) -> str:
    """The scorecard's summary line (the first bold line of the page)."""
    m = re.search(r"^\*\*(.+)\*\*$", report_text, flags=re.M)
    return m.group(1) if m else ""


def unbuilt_from_a_commit(commit: str) -> bool:
    """True for a label that names no commit the binary was built from."""
    return commit in ("", "unknown") or commit.endswith("-dirty")


def add(
    scale: str, results: Path, record: Path, replace: bool = False, note: str = "", allow_dirty: bool = False
) -> dict:
    """Add results/<scale>'s finished runs to the record; returns record.json."""
    now = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%dT%H:%MZ")
    rows = read_manifest(record)
    sources = result_files(results)
    added, replaced, mapped = [], [], []
    fresh = {key: run_row(path, *key, now) for key, path in sources.items()}
    for key, new in fresh.items():
        old = rows.get(key)
        if old and old["scene_sha1"] == new["scene_sha1"] and old["series_sha1"] == new["series_sha1"]:
            # already on record; a record made before it kept maps gets them
            # from the same bits (its row, commit and series stay)
            kept = record / "runs" / key[0] / key[1] / "result.h5"
            if kept.exists() and not has_maps(kept) and has_snapshots(sources[key]):
                mapped.append(key)
            continue
        if old and old["scene_sha1"] == new["scene_sha1"] and not replace:
            raise RecordError(
                f"{sources[key]}: the record's run of this scene (commit {old['git_commit']}) has other bits than "
                f"this one (commit {new['git_commit']}): one build per record; `add --replace` to take the new ones"
            )
        if unbuilt_from_a_commit(new["git_commit"]) and not allow_dirty:
            raise RecordError(
                f"{sources[key]}: made by a solver built from no commit (git_commit {new['git_commit']!r}): "
                "rebuild from a committed tree and rerun, or `add --allow-dirty`"
            )
        (replaced if old else added).append(key)
        rows[key] = new
    _check_consistent(rows, sources)
    _mark_copies(rows)
    staging = Path(tempfile.mkdtemp(dir=record.parent if record.parent.exists() else None, prefix=".record-"))
    try:
        if record.exists():
            shutil.copytree(record, staging, dirs_exist_ok=True)
        for key in added + replaced:
            write_compact(sources[key], staging / "runs" / key[0] / key[1] / "result.h5")
        for key in mapped:  # the recorded file as it is, plus the maps of the same bits' snapshots
            with h5py.File(staging / "runs" / key[0] / key[1] / "result.h5", "r+") as dst:
                _write_maps(sources[key], dst)
        library = results / "figures" / SHAPE_LIBRARY
        if library.exists():
            shutil.copyfile(library, staging / SHAPE_LIBRARY)
        source = _source_page(results, rows)
        page = _page(results, staging, source)
        meta_path = staging / "record.json"
        meta = json.loads(meta_path.read_text()) if meta_path.exists() else {"scale": scale, "sittings": []}
        if page is not None:
            (staging / "report.md").write_text(page)
            for src, dst in (
                (f"{source.stem}_scorecard.csv", "scorecard.csv"),
                (f"{source.stem}_scorecard_claims.csv", "scorecard_claims.csv"),
                ("tables/table2_study_results.csv", "table2_study_results.csv"),
            ):
                if (results / src).exists():
                    shutil.copyfile(results / src, staging / dst)
            meta["scorecard"] = headline(page)
            meta["scorecard_from"] = now if source.name == "report.md" else f"{now}, {source.name} (the runs so far)"
        elif not (staging / "report.md").exists() and rows:
            # No report page yet (the scale is not finished): the scorecard
            # over the runs finished so far, said to be partial.
            meta["scorecard"], _ = partial_scorecard(results, staging)
            meta["scorecard_from"] = f"{now}, over the {len(sources)} runs in {results.name}/ (no report page yet)"
        commits = sorted({r["git_commit"] for r in rows.values()})
        meta.update(
            runs=len(rows),
            simulated=sum(1 for r in rows.values() if not r["copy_of"]),
            commits={c: sum(1 for r in rows.values() if r["git_commit"] == c) for c in commits},
            mixed=len(commits) > 1,
            dirty=sorted(f"{s}/{c}" for (s, c), r in rows.items() if unbuilt_from_a_commit(r["git_commit"])),
        )
        if added or replaced or mapped or page is not None:
            meta["sittings"].append(
                {
                    "at": now,
                    "added": [f"{s}/{c}" for s, c in added],
                    "replaced": [f"{s}/{c}" for s, c in replaced],
                    **({"maps_added": [f"{s}/{c}" for s, c in mapped]} if mapped else {}),
                    "machine": this_machine(),
                    **({"note": note} if note else {}),
                }
            )
        with open(staging / "runs.csv", "w", newline="") as fh:
            w = csv.DictWriter(fh, fieldnames=MANIFEST_COLUMNS)
            w.writeheader()
            w.writerows(rows[k] for k in sorted(rows))
        meta_path.write_text(json.dumps(meta, indent=1) + "\n")
        draw(staging)
        problems = check(staging, rows_expected=rows)
        if problems:
            raise RecordError("; ".join(problems))
        record.parent.mkdir(parents=True, exist_ok=True)
        replace_directory(staging, record)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return meta


#: The figures a record draws from its own files (draw): the scorecard figure
#: that heads its page, and the README's picture where the record has its runs.
SCORECARD_PNG = "figures/scorecard.png"
README_PNG = "figures/readme.png"
README_RUNS = ("runs/void_ratio/dense/result.h5", "runs/void_ratio/loose/result.h5")


def _draw(script: str, args: list[str], png: Path) -> None:
    """figures/<script> -o PNG ARGS..., in a temporary folder (its PDF stays
    there: a record keeps none), the PNG resized into `png`."""
    import subprocess

    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / png.name
        r = subprocess.run(
            [sys.executable, str(REPO / "figures" / script), "-o", str(out), *args], capture_output=True, text=True
        )
        if r.returncode != 0:
            raise RecordError(f"figures/{script}: {r.stderr.strip().splitlines()[-1:] or r.returncode}")
        _resized_png(out, png)


def draw(record: Path) -> list[str]:
    """Remake from the record's own files what is drawn from them: the
    scorecard figure (figures/scorecard_figure.py, from scorecard.csv), the
    README's picture (figures/readme_figure.py, from the dense and loose C6
    runs, when the record holds them), and the page's layout around them
    (triaxdem.report_page: the figure and a short table per study after the
    headline; each figure's runs). Touches no run. Returns what it wrote."""
    from . import report_page

    wrote = []
    if (record / "scorecard.csv").exists():
        _draw("scorecard_figure.py", [str(record / "scorecard.csv")], record / SCORECARD_PNG)
        wrote.append(SCORECARD_PNG)
    runs = [record / r for r in README_RUNS if (record / r).exists()]
    if runs:
        _draw("readme_figure.py", [str(r) for r in runs], record / README_PNG)
        wrote.append(README_PNG)
    page = record / "report.md"
    if page.exists():
        rows = report_page.read_rows(record / "scorecard.csv") if (record / "scorecard.csv").exists() else None
        page.write_text(report_page.lay_out(page.read_text(), rows, SCORECARD_PNG))
        wrote.append("report.md")
    for png in (record / "figures").glob("scorecard_*.png"):  # a page-so-far's figure, redrawn above
        png.unlink()
    return wrote


#: The README's Status table lies between these lines; `readme-status`
#: prints it from the records, and a test checks the README against it.
STATUS_BEGIN = "<!-- status: made by `python -m triaxdem.record readme-status` from reproduction/*/; not edited -->"
STATUS_END = "<!-- end of status -->"


def readme_status(root: Path | None = None) -> str:
    """The README's Status table: per scale (config/scales/), its words, what
    is on record (runs, date, links) and the record's scorecard headline
    (record.json, as the record's page states it)."""
    import yaml

    root = REPO if root is None else root
    lines = [
        STATUS_BEGIN,
        "",
        "| scale | what | on record | scorecard headline (the record's) |",
        "|---|---|---|---|",
    ]
    for name in ("smoke", "fast", "paper", "exact"):
        words = yaml.safe_load((root / "config" / "scales" / f"{name}.yaml").read_text())["description"]
        rec = root / "reproduction" / name
        if (rec / "record.json").exists():
            meta = json.loads((rec / "record.json").read_text())
            last = meta["sittings"][-1]["at"][:10] if meta["sittings"] else ""
            where = f"reproduction/{name}"
            held = (
                f"[{meta['runs']} runs]({where}/report.md) ({meta['simulated']} simulated), {last}; "
                f"[scorecard figure]({where}/{SCORECARD_PNG})"
            )
            lines.append(f"| `{name}` | {words} | {held} | {meta.get('scorecard') or '(no page yet)'} |")
        else:
            lines.append(f"| `{name}` | {words} | not recorded | – |")
    return "\n".join([*lines, "", STATUS_END])


def size_bytes(record: Path) -> int:
    return sum(p.stat().st_size for p in record.rglob("*") if p.is_file())


def check(record: Path, rows_expected=None) -> list[str]:
    """What is wrong with a record: over the size cap, a manifest row without
    its file or a file without its row, a PDF or a snapshot in it."""
    out = []
    size = size_bytes(record)
    if size > SIZE_CAP_BYTES:
        out.append(f"{record}: {size / 2**20:.1f} MiB, over the cap of {SIZE_CAP_BYTES / 2**20:.0f} MiB")
    rows = rows_expected if rows_expected is not None else read_manifest(record)
    files = {(p.parent.parent.name, p.parent.name) for p in (record / "runs").glob("*/*/result.h5")}
    for key in sorted(set(rows) - files):
        out.append(f"{record}/runs.csv: {key[0]}/{key[1]} has no runs/{key[0]}/{key[1]}/result.h5")
    for key in sorted(files - set(rows)):
        out.append(f"{record}/runs/{key[0]}/{key[1]}/result.h5: not in runs.csv")
    for p in record.rglob("*.pdf"):
        out.append(f"{p}: PDFs stay out of the record")
    for p in (record / "runs").glob("*/*/result.h5"):
        with h5py.File(p, "r") as f:
            if len(f.get("snapshots", {})):
                out.append(f"{p}: holds snapshots")
    return out


#: The shape library a record keeps (`triax shapes -o`, 30 kB): the Table I
#: indexes of the scorecard's geometry rows, with no solver at hand.
SHAPE_LIBRARY = "shape_library.h5"


def record_results(scale: str, record: Path) -> dict[tuple[str, str], Path]:
    """The record's runs by (study, case), and every case of the scale whose
    scene is one of theirs, pointed at that run (scorecard.with_copies)."""
    from . import scorecard

    return scorecard.with_copies(scorecard.collect_results(record / "runs"), scale)


def rescore(scale: str, record: Path):
    """The scorecard of a record from its own files alone (the runs' series,
    the maps it keeps, its shape library): (number rows, claim rows)."""
    from . import scorecard

    library = record / SHAPE_LIBRARY
    return scorecard.build(record_results(scale, record), library if library.exists() else None)


def _replace_scorecard_section(page: str, section: str) -> str:
    """The report page with its scorecard section (from its heading to the
    next heading of the same level) replaced by `section`."""
    m = re.search(r"^## Reproduction scorecard.*?(?=^## |\Z)", page, flags=re.M | re.S)
    if not m:
        return page.rstrip("\n") + "\n\n" + section
    return page[: m.start()] + section.rstrip("\n") + "\n\n" + page[m.end() :]


def write_rescored(scale: str, record: Path) -> str:
    """Rescore a record in place (scorecard CSVs, the report page's scorecard
    section, record.json's headline, each file replaced atomically; then the
    figures drawn from them, `draw`); the headline."""
    from . import scorecard

    numbers, claims = rescore(scale, record)
    section = scorecard.markdown_section(numbers, claims, scale)
    now = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%dT%H:%MZ")

    def atomic(path: Path, write) -> None:
        tmp = path.with_name(path.name + ".tmp")
        write(tmp)
        os.replace(tmp, path)

    atomic(record / "scorecard.csv", lambda p: scorecard.write_csv(numbers, p))
    atomic(record / "scorecard_claims.csv", lambda p: scorecard.write_csv(claims, p, scorecard.CLAIM_CSV_COLUMNS))
    page = record / "report.md"
    if page.exists():
        text = _replace_scorecard_section(page.read_text(), section)
        atomic(page, lambda p: p.write_text(text))
    meta_path = record / "record.json"
    meta = json.loads(meta_path.read_text())
    meta["scorecard"] = headline(section)
    meta["scorecard_from"] = f"{now}, rescored from the record's own files (python -m triaxdem.record rescore)"
    atomic(meta_path, lambda p: p.write_text(json.dumps(meta, indent=1) + "\n"))
    draw(record)  # the scorecard figure and the page's layout around the new section
    return meta["scorecard"]


def show(record: Path, scale: str | None = None) -> str:
    """What a record holds, with its scorecard computed now from its own
    files (and the stored headline, where that differs)."""
    from . import scorecard

    meta = json.loads((record / "record.json").read_text())
    rows = read_manifest(record)
    numbers, claims = rescore(scale or meta["scale"], record)
    now = scorecard.summary_line(numbers, claims)
    stored = meta.get("scorecard", "")
    lines = [
        f"record of scale `{meta['scale']}`: {meta['runs']} runs ({meta['simulated']} simulated), "
        f"{size_bytes(record) / 2**20:.1f} MiB",
        "scorecard: " + now,
        "commits: "
        + ", ".join(f"{c} ({n} runs)" for c, n in meta["commits"].items())
        + (" -- mixed" if meta["mixed"] else ""),
    ]
    if stored != now:
        lines.insert(2, "stored scorecard (older definitions; `rescore` to update): " + (stored or "none"))
    if meta.get("dirty"):
        lines.append(f"built from uncommitted sources: {', '.join(meta['dirty'])}")
    for (s, c), r in sorted(rows.items()):
        made = f"copy of {r['copy_of']}" if r["copy_of"] else f"{float(r['wall_time_s']):.0f} s"
        lines.append(f"  {s}/{c}: {r['grains']} grains, commit {r['git_commit']}, {made}")
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("command", choices=("add", "show", "check", "rescore", "draw", "readme-status"))
    p.add_argument("--scale", help="required but for readme-status")
    p.add_argument("--results", type=Path, help="default results/<scale>")
    p.add_argument("--record", type=Path, help="default reproduction/<scale>")
    p.add_argument("--replace", action="store_true", help="take new bits for a recorded scene")
    p.add_argument("--note", default="", help="a line kept with this sitting in record.json")
    p.add_argument(
        "--allow-dirty", action="store_true", help="take runs whose solver was built from uncommitted sources"
    )
    a = p.parse_args(argv)
    if a.command == "readme-status":
        print(readme_status())
        return 0
    if not a.scale:
        p.error(f"{a.command} needs --scale")
    results = a.results or REPO / "results" / a.scale
    record = a.record or REPO / "reproduction" / a.scale
    try:
        if a.command == "add":
            if not results.is_dir():
                raise RecordError(f"{results}: no such results directory")
            meta = add(a.scale, results, record, a.replace, a.note, a.allow_dirty)
            print(f"{record}: {meta['runs']} runs; {meta['sittings'][-1] if meta['sittings'] else 'unchanged'}")
            print(show(record, a.scale))
        elif a.command == "draw":
            if not (record / "record.json").exists():
                raise RecordError(f"{record}: no record (record.json missing)")
            print(f"{record}: drew {', '.join(draw(record)) or 'nothing'}")
        elif a.command in ("show", "rescore"):
            if not (record / "record.json").exists():
                raise RecordError(f"{record}: no record (record.json missing)")
            if a.command == "rescore":
                print(f"{record}: rescored: {write_rescored(a.scale, record)}")
            print(show(record, a.scale))
        else:
            problems = check(record)
            for line in problems:
                print(line, file=sys.stderr)
            return 1 if problems else 0
    except RecordError as e:
        print(f"record: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
