"""The Python module against the command line: the same scenario gives the
same numbers, bit for bit (the CLI's CSV cells parsed as doubles); the
return map, the errors, the sweep and the catalogue. Small runs only (a few
hops, a 10-point native sweep): the whole file takes a few seconds."""

import json
import math
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import vppsim
from conftest import SCENARIOS, read_csv

FIG6 = os.path.join(SCENARIOS, "tslip-fig6-vppc-fp.xml")
FIG4 = os.path.join(SCENARIOS, "tslip-fig4-fp-map.xml")
FEW_HOPS = {"simulate@hops": 4}


def same_numbers(cells, values):
    """Each CSV cell, parsed as a double, equals the value exactly (NaN
    equal to NaN); text columns compare as text."""
    assert len(cells) == len(values)
    if values.dtype.kind == "U":
        return list(values) == cells
    parsed = np.array([float(c) if c != "" else math.nan for c in cells])
    return np.array_equal(parsed, values, equal_nan=True)


def test_run_gives_the_cli_numbers(cli, tmp_path):
    cli("run", FIG6, "--set", "simulate@hops=4", "--out", "cli", "--no-plots", "--quiet")
    result = vppsim.run(FIG6, set=FEW_HOPS)
    assert result.outcome == "completed"
    assert result.reason == ""
    for table in ("apex", "events", "trajectory"):
        csv_columns = read_csv(tmp_path / "cli" / f"{table}.csv")
        ours = getattr(result, table)
        assert list(ours) == list(csv_columns), table
        for name, cells in csv_columns.items():
            assert same_numbers(cells, ours[name]), f"{table}.csv {name}"
    with open(tmp_path / "cli" / "summary.json") as f:
        assert result.summary == json.load(f)
    assert len(result.apex["y"]) == 5  # the initial apex and 4 hops


def test_run_writes_only_when_asked_and_then_the_cli_files(cli, tmp_path):
    before = set(os.listdir(tmp_path))
    vppsim.run(FIG6, set=FEW_HOPS)
    assert set(os.listdir(tmp_path)) == before
    cli("run", FIG6, "--set", "simulate@hops=4", "--set", "output@plots=false", "--out", "cli", "--quiet")
    vppsim.run(FIG6, set={**FEW_HOPS, "output@plots": False}, out=tmp_path / "py")
    for name in ("apex.csv", "events.csv", "trajectory.csv", "summary.json"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name


def test_a_comparison_has_its_variants(cli):
    result = vppsim.run(os.path.join(SCENARIOS, "tslip-fig6-compare.xml"), set={"simulate@hops": 2})
    assert list(result.variants) == [v["name"] for v in result.summary["variants"]]
    for name, run in result.variants.items():
        assert run.outcome == "completed", name


def test_apex_map_returns_its_fixed_point():
    F = vppsim.ApexMap(FIG6, set={"simulate@engine": "native"})
    found = F.fixed_point()
    S = found["point"]
    assert np.max(np.abs(F(S) - S)) <= 1e-8
    # [P1] Fig. 5 at mu 0.36, r_VPP 0.08 m (scenarios/tslip-fig4-fp-map.xml).
    assert abs(found["lambda_max"] - 0.98309) < 1e-3
    assert np.array_equal(F.jacobian(S), found["jacobian"])
    assert F.hops > 0


def test_apex_map_gives_the_stability_analysis_numbers():
    # The map's lambda_max at a grid point of the sweep equals the sweep's.
    table = vppsim.sweep(FIG4, set={"sweep/parameter@steps": 2})
    mu = table["control/leg_placement/vbla@mu"]
    r = table["control/hip_torque/vppc@r_vpp"]
    F = vppsim.ApexMap(FIG6, set={"simulate@engine": "native", "control/leg_placement/vbla@mu": float(mu[0]),
                                  "control/hip_torque/vppc@r_vpp": float(r[0])})
    assert F.fixed_point()["lambda_max"] == table["lambda_max"][0]


def test_apex_map_of_a_designed_law_gives_the_study_lambda_max(tmp_path):
    # VPPC-LQR without a gain: designed as the study designs it, so the
    # map's lambda_max is the summary's ([P1] Fig. 6, 0.92977).
    lqr = tmp_path / "lqr.xml"
    lqr.write_text(open(FIG6).read().replace("<fixed/>", '<lqr weights="8 1 1" r="0"/>')
                   .replace("<expect ", "<analysis><stability/></analysis><expect "))
    summary = vppsim.run(lqr, set={"simulate@hops": 1, "simulate@engine": "native"}).summary
    F = vppsim.ApexMap(lqr, set={"simulate@engine": "native"})
    assert F.fixed_point()["lambda_max"] == summary["metrics"]["lambda_max"]
    assert abs(summary["metrics"]["lambda_max"] - 0.92977) < 1e-3


def test_a_failed_hop_raises_with_its_outcome():
    F = vppsim.ApexMap(FIG6)
    falling = np.array([1.125, math.radians(200), 0.0, 0.0])  # the trunk upside down
    nxt, outcome, reason, _ = F.hop(falling)
    assert nxt is None and outcome != "ok" and reason
    with pytest.raises(vppsim.HopFailure) as failure:
        F(falling)
    assert failure.value.outcome == outcome


def test_errors_carry_file_and_line_and_the_cli_text(cli, tmp_path):
    bad = tmp_path / "bad.xml"
    text = open(FIG6).read().replace('hops="1000"', 'hops="-3"')
    bad.write_text(text)
    with pytest.raises(vppsim.ScenarioError) as error:
        vppsim.read_scenario(bad)
    done = cli("validate", str(bad), check=False)
    assert done.returncode == 2
    assert done.stderr.strip() == "vppsim: " + str(error.value)
    assert error.value.file == str(bad)
    assert 'hops="-3"' in text.splitlines()[error.value.line - 1]
    assert isinstance(error.value, ValueError)


def test_a_bad_override_has_the_cli_text_and_no_line(cli):
    # The CLI names the --set option, not a place in the file; so does Python.
    with pytest.raises(vppsim.ScenarioError) as error:
        vppsim.read_scenario(FIG6, set={"control/leg_placement/vbla@mu": 5})
    done = cli("validate", FIG6, "--set", "control/leg_placement/vbla@mu=5", check=False)
    assert done.stderr.strip() == "vppsim: " + str(error.value)
    assert error.value.file is None and error.value.line is None


def test_a_sweep_equals_the_cli_sweep_csv(cli, tmp_path):
    cli("sweep", FIG4, "--set", "sweep/parameter@steps=2", "--out", "cli", "--no-plots", "--quiet",
        "--threads", "2")
    csv_columns = read_csv(tmp_path / "cli" / "sweep.csv")
    for threads in (2, 1):
        table = vppsim.sweep(FIG4, threads=threads, set={"sweep/parameter@steps": 2})
        assert list(table) == list(csv_columns)
        for name, cells in csv_columns.items():
            assert same_numbers(cells, np.asarray(table[name])), name


def test_calls_release_the_gil():
    # A run on another thread while this one keeps time: holding the GIL, the
    # run would stop this thread for its whole length; released, this
    # thread's longest pause is far shorter than the run.
    took = []

    def work():
        start = time.perf_counter()
        vppsim.run(FIG6, set={"simulate@hops": 20})
        took.append(time.perf_counter() - start)

    worker = threading.Thread(target=work)
    last, longest = time.perf_counter(), 0.0
    worker.start()
    while worker.is_alive():
        now = time.perf_counter()
        longest, last = max(longest, now - last), now
    worker.join()
    assert longest < 0.5 * took[0], (longest, took[0])


def test_laws_are_the_catalogue(cli):
    listing = cli("list").stdout
    slots = vppsim.laws()
    assert [s["slot"] for s in slots] == ["leg_placement", "hip_torque", "vpp_adaptation", "height", "flight_hip"]
    names = [law["name"] for s in slots for law in s["laws"]]
    for name in names:
        assert f"<{name}>" in listing or name in listing, name
    vbla = next(law for s in slots for law in s["laws"] if law["name"] == "vbla")
    assert any(p["name"] == "mu" for p in vbla["params"])


def test_a_bundled_scenario_by_its_name():
    assert vppsim.bundled_scenario("tslip-fig6-vppc-fp.xml") == FIG6
    assert vppsim.run("tslip-fig6-vppc-fp.xml", set={"simulate@hops": 1}).outcome == "completed"


def test_plugins_load_as_the_cli_loads_them(cli):
    # In a process of its own: a loaded law stays in the registry.
    plugin = os.environ["VPPSIM_TEST_PLUGIN"]
    script = ("import sys, vppsim; print(vppsim.load_plugins([sys.argv[1]], ''), end=''); "
              "print([l['name'] for s in vppsim.laws() for l in s['laws'] if l['name'].startswith('test.')])")
    done = subprocess.run([sys.executable, "-c", script, plugin], capture_output=True, text=True, check=True)
    listing = cli("--plugin", plugin, "list")
    assert done.stdout.splitlines()[:-1] == listing.stderr.splitlines()
    assert done.stdout.splitlines()[-1] == "['test.hold_trunk']"
    missing = "import vppsim; vppsim.load_plugins(['/nonexistent/lib.so'], '')"
    failed = subprocess.run([sys.executable, "-c", missing], capture_output=True, text=True)
    assert "vppsim.ScenarioError" in failed.stderr and "/nonexistent/lib.so" in failed.stderr
