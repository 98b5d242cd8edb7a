"""Default run (scripts/main.sh): braking in a turn through the packaged TankVehicle.fmu.

Maneuver (data/maneuvers/braking_in_turn_0.8deg_dry.csv, written by `tankdyn` from
src/simulation/maneuver.rs): 60 km/h, free speed, steer ramp 0 -> 0.8 deg road-wheel angle over
0.5-1.0 s, then a 68.95 kPa (10 psi) treadle step at 2 s, 10 s; dry road (road.mu = 1, the .tir's
own surface). Circular tank, fill 0.5, water, quasi-static liquid.

Writes <out>/tank_vehicle_braking_in_turn.csv (every output) and .png (speed, lateral
accelerations, yaw rates, roll, articulation, wheel slips, LTR, cargo c.g.).
"""
import argparse
import os
import pathlib

import numpy as np

G = 9.80665
REPO = pathlib.Path(__file__).resolve().parent.parent
WHEEL_ENDS = 12
LABELS = ["steer L", "steer R", "drive1 L", "drive1 R", "drive2 L", "drive2 R",
          "trailer1 L", "trailer1 R", "trailer2 L", "trailer2 R", "trailer3 L", "trailer3 R"]


def input_table(maneuver_csv):
    """The maneuver CSV plus the (unused) ABS inputs, as FMPy's structured input array."""
    raw = np.genfromtxt(maneuver_csv, delimiter=",", names=True, deletechars="")
    fields = [("time", float), ("steer", float), ("brake.treadle_pressure", float)]
    fields += [(f"brake.pressure_cmd[{k}]", float) for k in range(WHEEL_ENDS)]
    fields += [(f"brake.override[{k}]", bool) for k in range(WHEEL_ENDS)]
    table = np.zeros(len(raw), dtype=fields)
    for n in ("time", "steer", "brake.treadle_pressure"):
        table[n] = raw[n]
    return table


def outputs(fmu):
    from fmpy import read_model_description
    md = read_model_description(fmu)
    return [v.name for v in md.modelVariables if v.causality == "output"]


def simulate(fmu, maneuver_csv, start_values, output_interval=0.01):
    from fmpy import simulate_fmu
    table = input_table(maneuver_csv)
    names = ["steer", "brake.treadle_pressure"] + outputs(fmu)
    return simulate_fmu(fmu, start_values=start_values, input=table, output=names,
                        stop_time=float(table["time"][-1]), output_interval=output_interval)


def plot(result, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = result["time"]
    fig, ax = plt.subplots(4, 2, figsize=(13, 13), sharex=True)
    a = ax.flat
    p = next(a)
    p.plot(t, result["tractor.speed"] * 3.6, label="tractor.speed")
    p.set_ylabel("km/h")
    p2 = p.twinx()
    p2.plot(t, result["brake.treadle_pressure"] / 1e3, "k:", label="treadle [kPa]")
    p2.set_ylabel("treadle kPa")
    p.set_title("speed and treadle")
    p = next(a)
    for n in ("tractor.ay", "trailer.ay"):
        p.plot(t, result[n] / G, label=n)
    p.set_ylabel("g")
    p.set_title("lateral acceleration (body frame, + left)")
    p = next(a)
    for n in ("tractor.yaw_rate", "trailer.yaw_rate"):
        p.plot(t, np.degrees(result[n]), label=n)
    p.plot(t, np.degrees(result["steer"]) * 10, "k:", label="steer [0.1 deg]")
    p.set_ylabel("deg/s")
    p.set_title("yaw rate (+ left)")
    p = next(a)
    for n in ("tractor.roll", "trailer.roll"):
        p.plot(t, np.degrees(result[n]), label=n)
    p.set_ylabel("deg")
    p.set_title("roll (+ right side down)")
    p = next(a)
    p.plot(t, np.degrees(result["articulation"]), label="articulation")
    p.set_ylabel("deg")
    p.set_title("articulation (tractor - trailer yaw)")
    p = next(a)
    for k in range(WHEEL_ENDS):
        p.plot(t, result[f"wheel.slip[{k}]"], label=f"{k} {LABELS[k]}", lw=1)
    p.set_ylabel("-")
    p.set_title("longitudinal wheel slip (braking < 0)")
    p = next(a)
    p.plot(t, result["trailer.ltr"], label="trailer.ltr")
    p.set_ylabel("-")
    p.set_title("trailer lateral load transfer ratio")
    p = next(a)
    for n in ("cargo.cg.x", "cargo.cg.y", "cargo.cg.z"):
        p.plot(t, result[n], label=n)
    p.set_ylabel("m")
    p.set_title("cargo c.g. (tank frame)")
    for p in ax.flat:
        p.grid(True)
        p.legend(fontsize=7, ncol=2 if "slip" in p.get_title() else 1)
    for p in ax[-1]:
        p.set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def write_csv(result, path):
    names = result.dtype.names
    cols = [result[n].astype(float) for n in names]
    np.savetxt(path, np.column_stack(cols), delimiter=",", header=",".join(names), comments="", fmt="%.9e")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fmu", default=str(REPO / "fmu" / "TankVehicle.fmu"))
    p.add_argument("--maneuver", default=str(REPO / "data" / "maneuvers" / "braking_in_turn_0.8deg_dry.csv"))
    p.add_argument("--mu", type=float, default=1.0, help="road.mu (1 dry, 0.5 wet)")
    p.add_argument("--shape", default="circular")
    p.add_argument("--fill", type=float, default=0.5)
    p.add_argument("--cargo-model", default="quasi_static")
    p.add_argument("--out", default="out")
    a = p.parse_args()
    start = {"road.mu": a.mu, "tank.shape": a.shape, "cargo.fill": a.fill, "cargo.model": a.cargo_model,
             "speed.initial": 60.0 / 3.6, "speed.mode": "free"}
    result = simulate(a.fmu, a.maneuver, start)
    os.makedirs(a.out, exist_ok=True)
    csv = os.path.join(a.out, "tank_vehicle_braking_in_turn.csv")
    png = os.path.join(a.out, "tank_vehicle_braking_in_turn.png")
    write_csv(result, csv)
    plot(result, png, f"TankVehicle.fmu (FMPy): braking in a turn, 0.8 deg + 68.95 kPa at 2 s, 60 km/h, "
                      f"road.mu {a.mu}, {a.shape} fill {a.fill} {a.cargo_model}")
    t = result["time"]
    print(f"wrote {csv} and {png}")
    print(f"t = {t[-1]:.2f} s: speed {result['tractor.speed'][-1] * 3.6:.1f} km/h; peak trailer.ay "
          f"{np.max(result['trailer.ay']) / G:.3f} g; peak trailer.roll {np.degrees(np.max(result['trailer.roll'])):.2f} deg; "
          f"peak trailer.ltr {np.max(result['trailer.ltr']):.3f}; rollover {bool(np.any(result['rollover']))}")


if __name__ == "__main__":
    main()
