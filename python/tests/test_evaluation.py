"""unmac and simulate against `ridx unmac --json` and `ridx simulate --json`."""

from __future__ import annotations

import json
import threading

import pytest

import ridx


def location(latitude, longitude, **fields):
    base = ridx.decode("12" + "00" * 24)
    return ridx.encode({**base, "status": "airborne", "latitude": latitude, "longitude": longitude,
                        "altitude_geo": 100.0, "speed_horizontal": 10.0, "direction": 90.0,
                        "horiz_accuracy": 10, "vert_accuracy": 4, **fields})


A = [location(52.0, 4.0)]
B = [location(52.0005, 4.0005, direction=270.0)]


def test_unmac_equals_the_cli(cli):
    a_hex, b_hex = A[0].hex(), B[0].hex()
    want = cli.json_lines("unmac", a_hex, b_hex, "--json")[0]
    assert ridx.unmac(A, B) == want
    assert ridx.unmac(A[0], B[0].hex()) == want
    assert ridx.unmac([ridx.decode(A[0])], B) == want
    assert set(want["profiles"]) >= {"remote_id", "mac"}
    one = ridx.unmac(A, B, profile="remote_id")
    assert one["profiles"] == {"remote_id": want["profiles"]["remote_id"]}
    with pytest.raises(ValueError):
        ridx.unmac(A, B, profile="nonsense")
    want = cli.json_lines("unmac", a_hex, b_hex, "--json", "--interval", "0.1")[0]
    assert ridx.unmac(A, B, interval=0.1) == want


@pytest.mark.parametrize("policy", ["conservative", "cooperative"])
def test_unmac_under_a_policy_equals_the_cli(cli, policy):
    want = cli.json_lines("unmac", A[0].hex(), B[0].hex(), "--json", "--policy", policy)[0]
    got = ridx.unmac(A, B, policy=policy)
    assert got == want and got["policy"] == policy and "verdict" in got["trust"]["a"]


def test_unmac_refusals_name_the_cause():
    with pytest.raises(ridx.EvaluationError, match="no Location"):
        ridx.unmac([bytes.fromhex("02" + "12" + "00" * 23)], B)
    with pytest.raises(ridx.EvaluationError):
        ridx.unmac(A, B, policy="paranoid")


def test_simulate_equals_the_cli_with_the_same_seed(cli, tmp_path):
    options = dict(trajectories=3000, densities=[10.0, 50.0], intervals=[1.0, 0.1], seed=7)
    want = cli.json_lines("simulate", "--json", "--trajectories", "3000", "--densities", "10,50",
                          "--intervals", "1,0.1", "--seed", "7", "--out", str(tmp_path))[0]
    calls = []
    main = threading.get_ident()
    rows = ridx.simulate(**options, threads=2, progress=lambda done, total: calls.append((done, total)))
    assert rows == want["results"]
    assert ridx.study_config(**{k: v for k, v in options.items()}) == want["config"]
    assert calls and calls[-1][0] == calls[-1][1] and all(a <= b for (a, _), (b, _) in zip(calls, calls[1:]))
    # Another thread count, the same rows; a different seed, different events.
    assert ridx.simulate(**options, threads=1) == rows
    other = ridx.simulate(**{**options, "seed": 8})
    assert [r["events"] for r in other] != [r["events"] for r in rows]
    assert threading.get_ident() == main
    frame = pytest.importorskip("pandas") and ridx.to_pandas(rows)
    assert len(frame) == len(rows) and "per_flight_hour" in frame.columns


def test_simulate_refuses_bad_options():
    with pytest.raises(ridx.EvaluationError):
        ridx.simulate(trajectories=100, densities=[])
    with pytest.raises(ValueError):
        ridx.simulate(trajectories=100, error="imagined")


def test_simulate_releases_the_gil():
    """Another Python thread runs while the study does."""
    ticks = []
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(1)
            stop.wait(0.001)

    thread = threading.Thread(target=tick)
    thread.start()
    try:
        ridx.simulate(trajectories=20000, densities=[20.0], intervals=[1.0], threads=1)
    finally:
        stop.set()
        thread.join()
    assert len(ticks) > 5
