"""FMU state, reset and input derivatives through FMPy 0.3.32 (FMU2Slave, the real C ABI).

The key check: a state serialized in this process is deserialized in a fresh Python
interpreter (subprocess), which continues the run; its results are bit-identical to the
uninterrupted run here. Bad bytes are refused with fmi2Error, not a crash.
"""
import json
import pathlib
import subprocess
import sys

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from conftest import FMU_DIR

HERE = pathlib.Path(__file__).resolve().parent
N_WHEELS = 12


def fmu_path(name):
    path = FMU_DIR / f"{name}.fmu"
    assert path.exists(), f"{path} missing: run `cargo run --release -- package`"
    return str(path)


def open_slave(name, unzipdir=None):
    path = fmu_path(name)
    md = read_model_description(path)
    unzipdir = unzipdir or extract(path)
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=name.lower())
    slave.instantiate()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return slave, vr, unzipdir


def start(slave):
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()


# Deterministic input histories (functions of time only, so a run can be resumed anywhere).

def slosh_inputs(t):
    import math
    g = 9.80665
    return {"accel.x": -0.25 * g if t > 1.5 else 0.0, "accel.y": 0.3 * g * min(t / 2.0, 1.0),
            "tank.roll": 0.02 * math.sin(1.3 * t)}


def abs_inputs(t):
    """A braking vehicle whose wheels dip towards lock-up now and then, each at its own phase."""
    import math
    v = max(20.0 - 3.0 * t, 0.0)
    values = {"vehicle.speed": v, "brake.treadle_pressure": min(t / 0.3, 1.0) * 7e5}
    for k in range(N_WHEELS):
        dip = max(0.0, math.sin(2.0 * math.pi * 1.5 * t + 0.5 * k)) ** 3
        values[f"wheel.omega[{k}]"] = v / 0.49 * (1.0 - 0.6 * dip)
    return values


def vehicle_inputs(t):
    """Braking in a turn with the ABS interface toggling on one wheel end."""
    values = {"steer": 0.014 * min(t, 1.0), "brake.treadle_pressure": 6e5 if t > 1.0 else 0.0,
              "brake.pressure_cmd[6]": 2e5}
    return values


MODELS = {
    "TankSlosh": {
        "inputs": slosh_inputs,
        "outputs": ["cargo.cg.x", "cargo.cg.y", "cargo.cg.z", "cargo.force.x", "cargo.force.y", "cargo.moment.x"],
        "booleans": [],
        "h": 0.05,
    },
    "AbsController": {
        "inputs": abs_inputs,
        "outputs": [f"brake.pressure_cmd[{k}]" for k in range(N_WHEELS)] + [f"abs.wheel_accel[{k}]" for k in range(N_WHEELS)],
        "booleans": [f"brake.override[{k}]" for k in range(N_WHEELS)],
        "h": 0.002,
    },
    "TankVehicle": {
        "inputs": vehicle_inputs,
        "outputs": ["tractor.speed", "tractor.yaw_rate", "tractor.roll", "cargo.cg.y"] + [f"wheel.omega[{k}]" for k in range(N_WHEELS)],
        "booleans": [],
        "h": 0.01,
    },
}


def stateful_models():
    """TankSlosh, AbsController, and TankVehicle once it declares canSerializeFMUstate."""
    names = ["TankSlosh", "AbsController"]
    path = FMU_DIR / "TankVehicle.fmu"
    if path.exists() and read_model_description(str(path)).coSimulation.canSerializeFMUstate:
        names.append("TankVehicle")
    return names


def run(slave, vr, name, t0, t1):
    """Steps from t0 to t1; rows of the outputs as float.hex strings (exact)."""
    spec = MODELS[name]
    h = spec["h"]
    n = round((t1 - t0) / h)
    rows = []
    for i in range(n):
        t = t0 + i * h
        u = spec["inputs"](t)
        slave.setReal([vr[k] for k in u], list(u.values()))
        slave.doStep(t, h)
        row = [x.hex() for x in slave.getReal([vr[k] for k in spec["outputs"]])]
        if spec["booleans"]:
            row += [str(int(b)) for b in slave.getBoolean([vr[k] for k in spec["booleans"]])]
        rows.append(row)
    return rows


def worker(name, state_file, out_file):
    """Run in a fresh interpreter: restore the serialized state and continue from 2 s to 5 s."""
    slave, vr, _ = open_slave(name)
    state = slave.deSerializeFMUstate(pathlib.Path(state_file).read_bytes())
    slave.setFMUstate(state)
    rows = run(slave, vr, name, 2.0, 5.0)
    slave.freeFMUstate(state)
    slave.terminate()
    slave.freeInstance()
    pathlib.Path(out_file).write_text(json.dumps(rows))


@pytest.mark.parametrize("name", stateful_models())
def test_state_saved_here_continues_identically_in_a_new_interpreter(name, tmp_path):
    slave, vr, _ = open_slave(name)
    start(slave)
    run(slave, vr, name, 0.0, 2.0)
    state = slave.getFMUstate()
    data = slave.serializeFMUstate(state)
    state_file = tmp_path / "state.bin"
    state_file.write_bytes(data)
    uninterrupted = run(slave, vr, name, 2.0, 5.0)
    # restore in this process too: bit-identical
    slave.setFMUstate(state)
    assert run(slave, vr, name, 2.0, 5.0) == uninterrupted
    slave.freeFMUstate(state)
    slave.terminate()
    slave.freeInstance()

    out_file = tmp_path / "continued.json"
    code = (f"import sys; sys.path.insert(0, {str(HERE)!r}); import test_fmu_state as t; "
            f"t.worker({name!r}, {str(state_file)!r}, {str(out_file)!r})")
    subprocess.run([sys.executable, "-c", code], check=True, cwd=HERE, timeout=300)
    continued = json.loads(out_file.read_text())
    print(f"{name}: {len(data)} state bytes; {len(continued)} steps continued in a new interpreter")
    assert continued == uninterrupted
    if name == "AbsController":
        overrides = sum(1 for row in uninterrupted if "1" in row[-N_WHEELS:])
        assert overrides > 100, f"the ABS must act in the compared window ({overrides} steps)"


@pytest.mark.parametrize("name", ["TankSlosh", "AbsController"])
def test_bad_state_bytes_are_refused(name):
    slave, vr, _ = open_slave(name)
    start(slave)
    run(slave, vr, name, 0.0, 0.1)
    state = slave.getFMUstate()
    good = slave.serializeFMUstate(state)
    other_name = "AbsController" if name == "TankSlosh" else "TankSlosh"
    other, _, _ = open_slave(other_name)
    other_bytes = other.serializeFMUstate(other.getFMUstate())
    corrupt = bytearray(good)
    corrupt[len(good) // 2] ^= 0x01
    version = bytearray(good)
    version[8] = 7
    for what, data in [("truncated", good[:-5]), ("corrupt", bytes(corrupt)), ("other version", bytes(version)),
                       ("other FMU", other_bytes), ("garbage", b"\x00" * 3)]:
        with pytest.raises(FMICallException) as info:
            slave.deSerializeFMUstate(data)
        assert info.value.status == 3, what
    # still usable
    restored = slave.deSerializeFMUstate(good)
    slave.setFMUstate(restored)
    run(slave, vr, name, 0.1, 0.2)
    slave.freeInstance()
    other.freeInstance()


@pytest.mark.parametrize("name", stateful_models())
def test_reset_reruns_identically(name):
    slave, vr, _ = open_slave(name)
    start(slave)
    first = run(slave, vr, name, 0.0, 1.0)
    slave.reset()
    start(slave)
    assert run(slave, vr, name, 0.0, 1.0) == first
    slave.freeInstance()


def test_input_derivatives_through_fmpy():
    """TankSlosh: accel.y ramp over 0.2 s steps, with and without setRealInputDerivatives,
    against a 0.01 s held-input run sampled at the same times."""
    rate = 1.5

    def cg_y(h, derivative, t_end=2.0):
        slave, vr, _ = open_slave("TankSlosh")
        start(slave)
        if derivative:
            slave.setRealInputDerivatives([vr["accel.y"]], [1], [rate])
        out = {}
        for i in range(round(t_end / h)):
            t = i * h
            slave.setReal([vr["accel.y"]], [rate * t])
            slave.doStep(t, h)
            out[round(t + h, 9)] = slave.getReal([vr["cargo.cg.y"]])[0]
        slave.freeInstance()
        return out

    fine = cg_y(0.01, False)
    coarse, coarse_d = cg_y(0.2, False), cg_y(0.2, True)
    # the fine run lags by only 0.01 s: the reference at the coarse points
    err = lambda run: max(abs(run[t] - fine[t]) for t in run)
    e_held, e_deriv = err(coarse), err(coarse_d)
    print(f"TankSlosh cargo.cg.y, ramp {rate} m/s3: max |coarse - fine| = {e_held:.3e} m held, {e_deriv:.3e} m with derivatives")
    assert e_deriv < e_held / 10
