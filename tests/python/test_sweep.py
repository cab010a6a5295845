# lksim.sweep on local processes and on a Dask LocalCluster of 2 workers,
# against `lksim sweep` for the same variants.
import csv
import logging

import pytest

import lksim

VARY = {"vehicle.speed_kmh": [10, 20, 30], "road.friction": [0.5, 0.9]}
COMPARED = ["lane_departure", "first_departure_time_s", "max_abs_lateral_offset_m", "final_lateral_offset_m",
            "lk_activations", "mode_switches"]


def cli_rows(cli, tmp_path):
    out = tmp_path / "sweep.csv"
    cli("sweep", "paper_case1_straight", "--vary", "vehicle.speed_kmh=10,20,30", "--vary", "road.friction=0.5,0.9",
        "--csv", out)
    with open(out) as f:
        return list(csv.DictReader(f))


def check(rows, want):
    assert len(rows) == len(want) == 6
    for row, w in zip(rows, want):
        assert float(w["vehicle.speed_kmh"]) == row["vehicle.speed_kmh"]
        assert float(w["road.friction"]) == row["road.friction"]
        assert int(w["lane_departure"]) == int(row["lane_departure"])
        dep = row["first_departure_time_s"]
        assert (w["first_departure_time_s"] == "") == (dep is None)
        if dep is not None:
            assert float(w["first_departure_time_s"]) == dep
        for key in ("max_abs_lateral_offset_m", "final_lateral_offset_m", "lk_activations", "mode_switches"):
            assert float(w[key]) == row[key], key


def test_local_processes_equal_the_cli(cli, tmp_path):
    check(lksim.sweep("paper_case1_straight", vary=VARY, workers=2), cli_rows(cli, tmp_path))


def test_dask_local_cluster_equals_the_cli(cli, tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  silence_logs=logging.ERROR) as cluster, distributed.Client(cluster) as client:
        rows = lksim.sweep("paper_case1_straight", vary=VARY, client=client, chunk_size=2)
    check(rows, cli_rows(cli, tmp_path))
    assert set(COMPARED) <= set(rows[0])


def test_bad_sweeps_fail_before_running():
    with pytest.raises(lksim.InputError):
        lksim.sweep("paper_case1_straight", vary={})
    with pytest.raises(lksim.InputError, match="speed_kmh"):
        lksim.sweep("paper_case1_straight", vary={"vehicle.speed_kmh": [10, 9000]}, workers=1)
