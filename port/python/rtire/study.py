"""rtire.study: a design of experiments over tyres, vehicles, manoeuvres and named parameters,
each run one rtire.drive, run as independent tasks on Dask distributed (docs/scale-out.md).

    python3 -m rtire.study SPEC.toml [--out DIR] [--workers N | --scheduler tcp://HOST:PORT |
                                     --scheduler-file FILE] [--serial] [--per-run]

A spec (TOML):

    [study]
    name = "cornering"
    design = "grid"            # every combination, or "random": `samples` seeded draws
    samples = 40               # random only
    seed = 1                   # random only
    vehicles = ["builtin:small_car"]
    tyres = ["builtin:mf61_car", "builtin:harty_car"]   # both axles; "vehicle": the file's own
    manoeuvres = ["step-steer"]
    [parameters]               # rtire.drive options: a list (grid: every value; random: a choice)
    speed_mps = [15.0, 25.0]   #   or {min = a, max = b} (random only: uniform in [a, b))
    [fixed]                    # options of every run
    duration_s = 1.5

Every run is a pure function of its row of the design (rtire.drive is deterministic), and the
summary is written in run order with every float in its shortest exact form (repr), so
summary.csv and the per-run CSVs are identical, byte for byte, whatever the number of workers
and the order in which they finish, and equal to the serial run (--serial). A task that raises
is retried once; if it fails again its row says `failed` with the error, it is listed on stderr
and the exit status is 1: a run is never silently dropped.
"""
import argparse
import itertools
import os
import sys

import numpy as np

import rtire

OPTION_NAMES = ("speed_mps", "steer_rad", "step_time_s", "duration_s", "dt_s", "linear_slip", "parallel_steer", "model")
SUMMARY_METRICS = ("steps", "checks_failed", "max_abs_ay_mps2", "max_abs_yaw_rate_radps", "max_abs_vy_mps",
                   "final_vx_mps", "final_x_m", "final_y_m", "max_fz_N", "min_fz_N", "health_bits")


class SpecError(ValueError):
    """A study spec that cannot be run (unknown key, empty factor, bad range)."""


def load_spec(path):
    """Reads a TOML spec (tomllib, Python >= 3.11)."""
    import tomllib
    with open(path, "rb") as f:
        return tomllib.load(f)


def _factor(study, key, default):
    values = study.get(key, default)
    if not isinstance(values, list) or not values:
        raise SpecError("study.%s must be a non-empty list" % key)
    return values


def design(spec):
    """The runs of a spec, in run order: a list of dicts (run, vehicle, tyre, manoeuvre, options)."""
    study = dict(spec.get("study", {}))
    params = dict(spec.get("parameters", {}))
    fixed = dict(spec.get("fixed", {}))
    for name in list(params) + list(fixed):
        if name not in OPTION_NAMES:
            raise SpecError("unknown parameter '%s' (have %s)" % (name, ", ".join(OPTION_NAMES)))
    vehicles = _factor(study, "vehicles", ["builtin:small_car"])
    tyres = _factor(study, "tyres", ["vehicle"])
    manoeuvres = _factor(study, "manoeuvres", ["step-steer"])
    kind = study.get("design", "grid")
    if kind == "grid":
        for name, v in params.items():
            if not isinstance(v, list) or not v:
                raise SpecError("grid parameter '%s' must be a non-empty list" % name)
        axes = [vehicles, tyres, manoeuvres] + [params[n] for n in params]
        combos = itertools.product(*axes)
    elif kind == "random":
        combos = _random_combos(study, vehicles, tyres, manoeuvres, params)
    else:
        raise SpecError("study.design must be 'grid' or 'random'")
    runs = []
    for i, combo in enumerate(combos):
        vehicle, tyre, manoeuvre = combo[:3]
        options = dict(fixed)
        options.update(zip(params, combo[3:]))
        runs.append({"run": i, "vehicle": vehicle, "tyre": tyre, "manoeuvre": manoeuvre, "options": options,
                     "parameters": list(params)})
    return runs


def _random_combos(study, vehicles, tyres, manoeuvres, params):
    samples = int(study.get("samples", 0))
    if samples <= 0:
        raise SpecError("a random design needs study.samples > 0")
    rng = np.random.Generator(np.random.PCG64(int(study.get("seed", 0))))
    axes = [vehicles, tyres, manoeuvres] + [params[n] for n in params]
    combos = []
    for _ in range(samples):
        row = []
        for axis in axes:  # one draw per factor, in spec order: the design depends on the seed alone
            if isinstance(axis, list):
                row.append(axis[int(rng.integers(len(axis)))])
            elif isinstance(axis, dict) and set(axis) == {"min", "max"} and axis["max"] > axis["min"]:
                row.append(float(axis["min"] + (axis["max"] - axis["min"]) * rng.random()))
            else:
                raise SpecError("a random parameter is a list or {min = a, max = b} with b > a")
        combos.append(tuple(row))
    return combos


def _num(v):
    """A number's exact, shortest text (float repr), the same on every machine."""
    if isinstance(v, (bool, np.bool_)):
        return "1" if v else "0"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        return repr(float(v))
    return str(v)


def _history_csv(history):
    names = list(history)
    cols = [history[n] for n in names]
    lines = [",".join(names)]
    for i in range(len(cols[0])):
        lines.append(",".join(_num(c[i]) for c in cols))
    return "\n".join(lines) + "\n"


def run_one(run, per_run=False):
    """Runs one row of the design (rtire.drive) and returns its summary row (a dict of text
    cells) and, with per_run, its time history as CSV text. Deterministic: the same row gives the
    same bytes on any machine of the same build."""
    opts = dict(run["options"])
    model = opts.pop("model", None)
    tyre = None if run["tyre"] == "vehicle" else run["tyre"]
    r = rtire.drive(run["vehicle"], run["manoeuvre"], model=model, front=tyre, rear=tyre, **opts)
    h = r.history
    fz = np.concatenate([h["fz_%s_N" % w] for w in ("fl", "fr", "rl", "rr")])
    metrics = {
        "steps": len(h["t_s"]),
        "checks_failed": sum(1 for _, ok, _ in r.checks if not ok),
        "max_abs_ay_mps2": float(np.max(np.abs(h["ay_mps2"]))),
        "max_abs_yaw_rate_radps": float(np.max(np.abs(h["yaw_rate_radps"]))),
        "max_abs_vy_mps": float(np.max(np.abs(h["vy_mps"]))),
        "final_vx_mps": float(h["vx_mps"][-1]),
        "final_x_m": float(h["x_m"][-1]),
        "final_y_m": float(h["y_m"][-1]),
        "max_fz_N": float(np.max(fz)),
        "min_fz_N": float(np.min(fz)),
        "health_bits": int(np.bitwise_or.reduce(h["health"])),
    }
    row = _row_head(run)
    row.update({k: _num(v) for k, v in metrics.items()})
    row.update({"status": "ok", "error": ""})
    return {"row": row, "csv": _history_csv(h) if per_run else None}


def _row_head(run):
    head = {"run": str(run["run"]), "vehicle": run["vehicle"], "tyre": run["tyre"], "manoeuvre": run["manoeuvre"]}
    for name in run["parameters"]:
        head[name] = _num(run["options"][name])
    return head


def _failed(run, error):
    row = _row_head(run)
    row.update({k: "" for k in SUMMARY_METRICS})
    row.update({"status": "failed", "error": "%s: %s" % (type(error).__name__, error)})
    return {"row": row, "csv": None}


def run_serial(runs, per_run=False):
    """The runs one after the other in this process, each retried once on an exception, as the
    distributed run does."""
    results = []
    for run in runs:
        for attempt in (1, 2):
            try:
                results.append(run_one(run, per_run))
                break
            except Exception as e:  # noqa: BLE001 - reported in the row, never dropped
                if attempt == 2:
                    results.append(_failed(run, e))
    return results


def submit(client, runs, per_run=False, name="study"):
    """Submits every run as a Dask task (one retry on an exception); the futures in run order."""
    keys = ["rtire-%s-%06d" % (name, run["run"]) for run in runs]
    return client.map(run_one, runs, per_run=per_run, key=keys, retries=1, pure=False)


def gather(futures, runs):
    """The results of submit's futures in run order; a task that failed (after its retry, or
    its workers lost too often) becomes its `failed` row."""
    from distributed import wait
    wait(futures)
    results = []
    for run, f in zip(runs, futures):
        if f.status == "finished":
            results.append(f.result())
        else:
            results.append(_failed(run, f.exception()))
    return results


def _worker_version():
    import rtire as r
    return r.__version__


def check_workers(client):
    """Refuses a cluster whose workers import another rtire version than this process: their
    runs would not be this build's numbers. Returns the number of workers."""
    versions = client.run(_worker_version)
    other = {w: v for w, v in versions.items() if v != rtire.__version__}
    if other:
        raise SpecError("workers run another rtire than %s: %s" % (rtire.__version__, other))
    return len(versions)


def run_distributed(runs, scheduler=None, workers=2, per_run=False, name="study", scheduler_file=None):
    """Runs on the Dask cluster at `scheduler` (tcp://HOST:PORT) or described by
    `scheduler_file` (dask scheduler --scheduler-file), or on a LocalCluster of `workers`
    single-threaded worker processes bound to 127.0.0.1."""
    from distributed import Client, LocalCluster
    if scheduler or scheduler_file:
        with (Client(scheduler_file=scheduler_file) if scheduler_file else Client(scheduler)) as client:
            check_workers(client)
            return gather(submit(client, runs, per_run, name), runs)
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        return gather(submit(client, runs, per_run, name), runs)


def summary_csv(results):
    """The summary table: one line per run in run order, the design's columns, the metrics,
    status and error."""
    rows = [r["row"] for r in results]
    if not rows:
        return ""
    names = list(rows[0])
    lines = [",".join(names)]
    for row in rows:
        lines.append(",".join(_csv_cell(row[n]) for n in names))
    return "\n".join(lines) + "\n"


def _csv_cell(text):
    return '"%s"' % text.replace('"', '""') if any(c in text for c in ',"\n') else text


def write(results, out):
    """Writes OUT/summary.csv and, where the results carry them, OUT/runs/run-NNNNNN.csv."""
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "summary.csv"), "w", newline="") as f:
        f.write(summary_csv(results))
    for r in results:
        if r["csv"] is not None:
            os.makedirs(os.path.join(out, "runs"), exist_ok=True)
            with open(os.path.join(out, "runs", "run-%06d.csv" % int(r["row"]["run"])), "w", newline="") as f:
                f.write(r["csv"])


def run(spec, scheduler=None, workers=2, serial=False, per_run=False, out=None, scheduler_file=None):
    """Runs a spec (a dict, or a TOML path) and returns the results in run order (each a dict:
    `row`, the summary row; `csv`, the history with per_run); writes them to `out` if given."""
    if isinstance(spec, (str, os.PathLike)):
        spec = load_spec(spec)
    runs = design(spec)
    name = str(spec.get("study", {}).get("name", "study"))
    if serial:
        results = run_serial(runs, per_run)
    else:
        results = run_distributed(runs, scheduler, workers, per_run, name, scheduler_file)
    if out:
        write(results, out)
    return results


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m rtire.study", description=__doc__.splitlines()[0])
    ap.add_argument("spec", help="the study spec (TOML)")
    ap.add_argument("--out", default="study-out", help="output directory (summary.csv, runs/)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    ap.add_argument("--scheduler", help="an existing Dask scheduler, tcp://HOST:PORT")
    ap.add_argument("--scheduler-file", help="an existing Dask scheduler's file (dask scheduler --scheduler-file)")
    ap.add_argument("--serial", action="store_true", help="run in this process, without Dask")
    ap.add_argument("--per-run", action="store_true", help="also write every run's time history")
    args = ap.parse_args(argv)
    try:
        results = run(args.spec, args.scheduler, args.workers, args.serial, args.per_run, args.out,
                      args.scheduler_file)
    except (SpecError, OSError) as e:
        print("rtire.study: %s" % e, file=sys.stderr)
        return 2
    failed = [r["row"] for r in results if r["row"]["status"] != "ok"]
    for row in failed:
        print("rtire.study: run %s failed: %s" % (row["run"], row["error"]), file=sys.stderr)
    print("rtire.study: %d runs, %d failed; wrote %s" % (len(results), len(failed),
                                                         os.path.join(args.out, "summary.csv")))
    return 1 if failed else 0


if __name__ == "__main__":
    # Through the importable module, so the tasks pickle as rtire.study.run_one for the workers.
    from rtire import study as _study
    sys.exit(_study.main())
