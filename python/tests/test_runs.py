"""rescue.run against `rescue run`: the same summaries and fingerprints on every paper
example, and the same samples, residuals and trace, bit for bit."""
import json
import os

import numpy as np
import pytest

import rescue
from conftest import EXAMPLES, PAPER, cli, cli_json, without_wall_time


@pytest.mark.parametrize("example", EXAMPLES)
def test_summary_and_fingerprint_equal_the_command_lines(example):
    path = os.path.join(PAPER, example)
    expected = cli_json("run", path)
    got = rescue.run(rescue.Scenario.load(path))
    assert without_wall_time(got.summary) == without_wall_time(expected)
    assert got.fingerprint == expected["fingerprint"]


def g17(x):
    return "%.17g" % x


@pytest.mark.parametrize("example", ["example1.json", "example2.json"])
def test_samples_residuals_and_trace_equal_the_files_bit_for_bit(example, tmp_path):
    path = os.path.join(PAPER, example)
    r = cli("run", path, "--samples", tmp_path / "s.csv", "--sample-dt", "0.01", "--residuals", tmp_path / "r.csv",
            "--trace", tmp_path / "t.jsonl")
    assert r.status == 0, r.err
    got = rescue.run(path, samples=0.01, residuals=True, trace=True)
    # Samples: every row printed as the CLI prints it (%.17g) is the CLI's line.
    lines = (tmp_path / "s.csv").read_text().splitlines()
    n = got.summary["agents"]
    assert lines[0] == ",".join(["t"] + [f"p{i}" for i in range(n)] + [f"v{i}" for i in range(n)])
    rows = np.column_stack([got.times, got.positions, got.velocities])
    assert len(lines) - 1 == len(rows)
    assert [",".join(map(g17, row)) for row in rows] == lines[1:]
    # The long DataFrame holds the same numbers.
    df = got.samples
    assert np.array_equal(df["position"].to_numpy().reshape(-1, n), got.positions)
    assert list(df.columns) == ["time", "agent", "position", "velocity"]
    # Residuals, row by row.
    res = got.residuals
    text = [f"{g17(t)},{d},{j},{g17(v)},{g17(e)}" for t, d, j, v, e in res.itertuples(index=False)]
    assert text == (tmp_path / "r.csv").read_text().splitlines()[1:]
    # Trace: the JSONL's records, in order.
    assert got.trace_records() == [json.loads(line) for line in (tmp_path / "t.jsonl").read_text().splitlines()]
    assert len(got.trace) == len(got.trace_records())


def test_recording_never_changes_the_run():
    path = os.path.join(PAPER, "example1.json")
    plain = rescue.run(path)
    recorded = rescue.run(path, samples=0.001, residuals=True, residual_agents=[6], trace=True)
    assert without_wall_time(plain.summary) == without_wall_time(recorded.summary)
    assert set(recorded.residuals["detector"]) == {6}


def test_propagation_methods_agree_with_the_command_line():
    path = os.path.join(PAPER, "example1.json")
    for method in ("dense", "cascade", "sparse"):
        expected = cli_json("run", path, "--propagation", method)
        got = rescue.run(path, propagation=method, threads=2)
        assert without_wall_time(got.summary) == without_wall_time(expected), method


def test_detections_and_isolations_are_the_summarys():
    r = rescue.run(os.path.join(PAPER, "example1.json"))
    assert len(r.detections) == len(r.summary["detections"]) == 9
    assert r.detections.iloc[0].to_dict() == r.summary["detections"][0]
    assert [[i, j] for i, j in zip(r.isolations["i"], r.isolations["j"])] == \
        [d["link"] for d in r.summary["isolated_links"]]


def test_outputs_not_recorded_say_how_to_record_them():
    r = rescue.run(os.path.join(PAPER, "example1.json"))
    with pytest.raises(ValueError, match="samples=dt"):
        r.samples
    with pytest.raises(ValueError, match="residuals=True"):
        r.residuals


@pytest.mark.parametrize("kwargs, path, expected", [
    ({"samples": 0}, "samples", "expected a positive sampling interval in seconds"),
    ({"samples": -1.0}, "samples", "expected a positive sampling interval in seconds"),
    ({"samples": 1e-10}, "samples", "grid"),
    ({"threads": 0}, "threads", "expected an integer in 1..256, got 0"),
    ({"threads": 2.5}, "threads", "expected an integer, got 2.5"),
    ({"samples": "0.1"}, "samples", "expected a number, got '0.1'"),
    ({"residuals": True, "residual_agents": [1.5]}, "residual_agents", "expected an integer, got 1.5"),
    ({"residuals": True, "residual_agents": 6}, "residual_agents", "expected a list of integers, got 6"),
    ({"trace": "yes"}, "trace", "expected True or False, got 'yes'"),
    ({"residuals": True, "residual_agents": []}, "residual_agents", "expected at least one agent id"),
    ({"residuals": True, "residual_agents": [2**40]}, "residual_agents", "expected an integer in"),
    ({"propagation": "euler"}, "propagation", 'expected "auto", "dense", "cascade" or "sparse", got "euler"'),
    ({"residuals": True, "residual_agents": [8]}, "residual_agents", "expected agent ids in 0..7"),
])
def test_bad_arguments_raise_input_error_naming_the_argument(kwargs, path, expected):
    with pytest.raises(rescue.InputError) as e:
        rescue.run(os.path.join(PAPER, "example1.json"), **kwargs)
    assert e.value.file == "rescue.run" and e.value.path == path
    assert expected in e.value.expected
    assert str(e.value) == f"rescue.run: {path}: {e.value.expected}"


def test_residuals_of_a_run_without_observers_are_refused_as_the_cli_refuses_them(tmp_path):
    path = os.path.join(PAPER, "example1_none.json")
    r = cli("run", path, "--residuals", tmp_path / "r.csv")
    assert r.status == 2
    with pytest.raises(rescue.InputError) as e:
        rescue.run(path, residuals=True)
    assert (e.value.file, e.value.path) == (path, "detector.kind")
    # The same line, naming the argument as Python spells it.
    assert str(e.value).replace("residuals=True needs", "--residuals needs") == r.err.strip()[len("rescue: "):]


def test_recorded_arrays_are_read_only_and_results_pickle():
    import pickle

    r = rescue.run(os.path.join(PAPER, "example1.json"), samples=0.1, residuals=True)
    with pytest.raises(ValueError, match="read-only"):
        r.positions[0, 0] = 999.0
    back = pickle.loads(pickle.dumps(r))
    assert back.summary == r.summary and np.array_equal(back.positions, r.positions)
    assert back.residuals.equals(r.residuals)
    assert r.residuals["detector"].dtype == np.int64
