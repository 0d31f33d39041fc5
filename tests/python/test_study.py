"""rtire.study on Dask distributed (docs/scale-out.md): the distributed summary and per-run CSVs
equal the serial run byte for byte, a worker killed mid-study changes nothing, failures are
reported, not dropped. Clusters are LocalClusters of worker processes bound to 127.0.0.1."""
import os
import signal
import subprocess
import sys
import time

import pytest

import rtire
from rtire import study

# A subprocess imports the package under test wherever it runs.
PACKAGE_ENV = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(os.path.abspath(rtire.__file__))))

# 48 runs: 2 tyres x 2 manoeuvres x 3 speeds x 4 steer amplitudes, short manoeuvres.
GRID = {
    "study": {"name": "grid48", "design": "grid", "vehicles": ["builtin:small_car"],
              "tyres": ["builtin:mf61_car", "builtin:harty_car"], "manoeuvres": ["step-steer", "ramp-steer"]},
    "parameters": {"speed_mps": [15.0, 20.0, 25.0], "steer_rad": [0.01, 0.02, 0.03, 0.04]},
    "fixed": {"duration_s": 0.8, "step_time_s": 0.1},
}
RANDOM = {
    "study": {"name": "random40", "design": "random", "samples": 40, "seed": 7,
              "tyres": ["builtin:mf61_car", "builtin:linear_car", "vehicle"], "manoeuvres": ["step-steer", "brake"]},
    "parameters": {"speed_mps": {"min": 12.0, "max": 30.0}, "steer_rad": [0.01, 0.03]},
    "fixed": {"duration_s": 0.6, "step_time_s": 0.1},
}


def local_cluster(workers=2):
    from distributed import LocalCluster
    return LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                        dashboard_address=None)


@pytest.fixture(scope="module")
def cluster():
    """One LocalCluster of 2 worker processes for the equality tests (its start is most of their time)."""
    with local_cluster(2) as c:
        yield c


def test_grid_study_on_two_workers_equals_the_serial_run(tmp_path, cluster):
    runs = study.design(GRID)
    assert len(runs) == 48
    serial = study.run_serial(runs, per_run=True)
    study.write(serial, str(tmp_path / "serial"))
    # Through --scheduler, as on a multi-node cluster (the workers' rtire version is checked).
    distributed = study.run(GRID, scheduler=cluster.scheduler_address, per_run=True, out=str(tmp_path / "dask"))
    assert study.summary_csv(distributed) == study.summary_csv(serial)
    a = (tmp_path / "serial" / "summary.csv").read_bytes()
    b = (tmp_path / "dask" / "summary.csv").read_bytes()
    assert a == b and a.count(b"\n") == 49
    for i in range(48):
        name = "run-%06d.csv" % i
        assert (tmp_path / "dask" / "runs" / name).read_bytes() == (tmp_path / "serial" / "runs" / name).read_bytes()
    rows = [r["row"] for r in serial]
    assert all(r["status"] == "ok" for r in rows)
    assert len({r["max_abs_ay_mps2"] for r in rows}) > 40  # the runs differ from each other


def test_random_design_is_seeded_and_its_study_equals_the_serial_run(cluster):
    a, b = study.design(RANDOM), study.design(RANDOM)
    assert a == b and len(a) == 40
    other = study.design(dict(RANDOM, study=dict(RANDOM["study"], seed=8)))
    assert other != a
    speeds = [r["options"]["speed_mps"] for r in a]
    assert min(speeds) >= 12.0 and max(speeds) < 30.0 and len(set(speeds)) == 40
    assert {r["tyre"] for r in a} == {"builtin:mf61_car", "builtin:linear_car", "vehicle"}
    serial = study.summary_csv(study.run_serial(a))
    from distributed import Client
    with Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        # Submitted in reverse: the finish order changes, the table does not.
        futures = study.submit(client, a[::-1], name="reversed")
        results = study.gather(futures, a[::-1])[::-1]
    assert study.summary_csv(results) == serial


def test_a_worker_killed_during_a_study_changes_nothing():
    spec = dict(GRID, fixed={"duration_s": 1.5, "step_time_s": 0.1, "model": "two-track"})
    runs = study.design(spec)
    serial = study.summary_csv(study.run_serial(runs))
    from distributed import Client
    with local_cluster(2) as cluster, Client(cluster) as client:
        pids = client.run(os.getpid)
        futures = study.submit(client, runs, name="kill")
        victim = None
        deadline = time.monotonic() + 30
        while victim is None and time.monotonic() < deadline:
            done = sum(f.done() for f in futures)
            busy = {w: keys for w, keys in client.processing().items() if keys}
            if done >= 1 and busy:
                victim = sorted(busy)[0]
                lost = list(busy[victim])
                os.kill(pids[victim], signal.SIGKILL)
            else:
                time.sleep(0.01)
        assert victim is not None, "no worker was busy after the first result"
        assert lost and done < len(runs)
        results = study.gather(futures, runs)
        assert pids[victim] not in client.run(os.getpid).values()
    assert study.summary_csv(results) == serial
    assert all(r["row"]["status"] == "ok" for r in results)


def test_failed_runs_are_reported_not_dropped(tmp_path):
    spec = {"study": {"name": "bad", "tyres": ["builtin:mf61_car", str(tmp_path / "absent.tir")]},
            "fixed": {"duration_s": 0.3}}
    runs = study.design(spec)
    serial = study.run_serial(runs)
    assert [r["row"]["status"] for r in serial] == ["ok", "failed"]
    assert "LoadError" in serial[1]["row"]["error"] and "absent.tir" in serial[1]["row"]["error"]
    spec_path = tmp_path / "bad.toml"
    spec_path.write_text('[study]\nname = "bad"\ntyres = ["builtin:mf61_car", "%s"]\n[fixed]\nduration_s = 0.3\n'
                         % (tmp_path / "absent.tir"))
    p = subprocess.run([sys.executable, "-m", "rtire.study", str(spec_path), "--out", str(tmp_path / "out"),
                        "--workers", "1"], capture_output=True, text=True, cwd=str(tmp_path), env=PACKAGE_ENV)
    assert p.returncode == 1, p.stderr
    assert "run 1 failed: LoadError" in p.stderr
    assert (tmp_path / "out" / "summary.csv").read_text() == study.summary_csv(serial)
    with pytest.raises(study.SpecError, match="unknown parameter 'speed'"):
        study.design({"parameters": {"speed": [1.0]}})
