"""Cross-check reference results (issue 6 item 7) against the packaged FMUs with FMPy 0.3.32.

For TankSlosh and TankVehicle: read reference/<Model>/<Model>_in.csv and _ref.opt, run
fmu/<Model>.fmu with `simulate_fmu` (that input, StartTime/StopTime, output_interval =
StepSize, relative_tolerance = RelTol, the FMU's default parameters) and compare every column
of <Model>_ref.csv: |fmu - ref| <= RelTol x max|ref column| (a column that is zero
throughout: <= RelTol). The reference was computed from the library, not from the FMU
(`cargo run --release -- reference`, src/reference.rs). Also: the FMU carries the three
files under extra/reference/, byte-equal to the repository copies. Missing files fail.
"""
import pathlib
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.util import read_csv

REPO = pathlib.Path(__file__).resolve().parent.parent
MODELS = ["TankSlosh", "TankVehicle"]
FMU_FOLDER = "extra/reference"


def files(model):
    return [f"{model}_in.csv", f"{model}_ref.csv", f"{model}_ref.opt"]


def repo_file(model, name):
    path = REPO / "reference" / model / name
    assert path.is_file(), f"{path} missing: run `cargo run --release -- reference`"
    return path


def fmu_path(model):
    path = REPO / "fmu" / f"{model}.fmu"
    assert path.is_file(), f"{path} missing: run `cargo run --release -- package`"
    return path


def read_opt(path):
    """The cross-check .opt file: `Name, value` lines."""
    opts = {}
    for line in path.read_text().splitlines():
        if line.strip():
            key, value = (s.strip() for s in line.split(",", 1))
            opts[key] = float(value)
    for key in ("StartTime", "StopTime", "StepSize", "RelTol"):
        assert key in opts, f"{path}: no {key}"
    return opts


@pytest.mark.parametrize("model", MODELS)
def test_fmu_carries_the_reference_files_under_extra(model):
    with zipfile.ZipFile(fmu_path(model)) as z:
        names = set(z.namelist())
        for name in files(model):
            entry = f"{FMU_FOLDER}/{name}"
            assert entry in names, f"{model}.fmu has no {entry}"
            assert z.read(entry) == repo_file(model, name).read_bytes(), f"{model}.fmu: {entry} differs from reference/{model}/{name}"


@pytest.mark.parametrize("model", MODELS)
def test_fmu_reproduces_the_reference_result(model):
    opts = read_opt(repo_file(model, f"{model}_ref.opt"))
    inputs = read_csv(repo_file(model, f"{model}_in.csv"))
    ref = read_csv(repo_file(model, f"{model}_ref.csv"))
    names = [n for n in ref.dtype.names if n != "time"]
    assert 1 <= len(names) <= 10
    result = simulate_fmu(str(fmu_path(model)), start_time=opts["StartTime"], stop_time=opts["StopTime"],
                          output_interval=opts["StepSize"], relative_tolerance=opts["RelTol"],
                          input=inputs, output=names)
    assert len(result) == len(ref), f"{model}: {len(result)} rows, reference {len(ref)}"
    assert np.max(np.abs(result["time"] - ref["time"])) < 1e-9
    rel_tol = opts["RelTol"]
    worst = 0.0
    lines = []
    for n in names:
        scale = np.max(np.abs(ref[n]))
        scale = scale if scale > 0 else 1.0
        dev = np.abs(result[n] - ref[n]) / scale
        k = int(np.argmax(dev))
        lines.append(f"  {n}: max |fmu - ref| = {dev[k] * scale:.3e} ({dev[k]:.2e} of max|ref| = {scale:.4g}) at t = {ref['time'][k]:.2f} s")
        worst = max(worst, dev[k])
        assert dev[k] <= rel_tol, f"{model} {n}: {result[n][k]} vs {ref[n][k]} at t = {ref['time'][k]} (deviation {dev[k]:.3e} of the column scale > RelTol {rel_tol})"
    print(f"{model}: {len(names)} variables, largest deviation {worst:.2e} of the column scale (RelTol {rel_tol})")
    print("\n".join(lines))


def test_the_comparison_can_fail():
    """A reference shifted by one communication step (the inputs applied one step late or early)
    is far outside RelTol: the check would see a master that handles the input table differently."""
    ref = read_csv(repo_file("TankVehicle", "TankVehicle_ref.csv"))
    opts = read_opt(repo_file("TankVehicle", "TankVehicle_ref.opt"))
    y = ref["tractor.yaw_rate"]
    dev = np.max(np.abs(y[1:] - y[:-1])) / np.max(np.abs(y))
    assert dev > 100 * opts["RelTol"], dev
